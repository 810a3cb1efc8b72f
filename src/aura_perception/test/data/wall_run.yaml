# The robot 12 ft from the yard's east wall, facing it: a move of 20 ft would end in the wall.
map: ../../../aura_schema_manager/test/data/open_yard.yaml
units: feet
border: wall
robot_start: {x: 48.0, y: 15.0, yaw_deg: 0.0}
goal: {x: 58.0, y: 15.0}

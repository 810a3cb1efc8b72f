# The goal lies beyond the lawn: with grass impassable (L1066-1070, after rain) there is no route.
map: grass_moat.yaml
units: feet
border: wall
robot_start: {x: 8.0, y: 15.0, yaw_deg: 0.0}
goal: {x: 50.0, y: 15.0}

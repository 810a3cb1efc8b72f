# Drunken-sailor wall following into a door (digest AS-11): the robot 5 ft from the wall.
map: wall_door.yaml
units: feet
border: wall
robot_start: {x: 5.0, y: 20.0, yaw_deg: 0.0}

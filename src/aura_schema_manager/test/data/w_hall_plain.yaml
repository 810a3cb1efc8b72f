# Hall following with the robot 1 ft off the centreline (digest AS-9).
map: hall_plain.yaml
units: feet
border: wall
robot_start: {x: 4.0, y: 5.0, yaw_deg: 0.0}

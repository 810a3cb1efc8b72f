# The pilot's end-to-end mission: from the west of the yard to the east past the building; a
# cone nobody mapped stands beside the second leg, 1.3 ft off its line.
map: pilot_yard.yaml
units: feet
border: wall
robot_start: {x: 6.0, y: 25.0, yaw_deg: 0.0}
goal: {x: 72.0, y: 25.0}
unmodeled_obstacles:
  - {name: cone, shape: circle, center: [48.0, 43.6], radius: 0.6, height: 3.0}

# The south hall is blocked wall to wall by a cart nobody mapped: the hall's stay-on-path does
# not yield (L2200-2210), so the pilot reports the blockage and the navigator replans through the
# north hall.
map: two_halls.yaml
units: feet
border: wall
robot_start: {x: 4.0, y: 3.5, yaw_deg: 0.0}
goal: {x: 56.0, y: 3.5}
unmodeled_obstacles:
  - {name: cart, shape: polygon, polygon: [[30, 0.2], [32.5, 0.2], [32.5, 6.8], [30, 6.8]], height: 3.5}

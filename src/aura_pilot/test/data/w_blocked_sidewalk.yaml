# A crate nobody mapped stands on the sidewalk, a little off its centre: the sidewalk's
# stay-on-path yields (Fig. 49, L2225-2229) and the robot steps onto the grass round it, with no
# new route.
map: sidewalk_lawn.yaml
units: feet
border: open
robot_start: {x: 4.0, y: 15.0, yaw_deg: 0.0}
goal: {x: 64.0, y: 15.0}
unmodeled_obstacles:
  - {name: crate, shape: polygon, polygon: [[33, 13.5], [36, 13.5], [36, 17.5], [33, 17.5]], height: 3.5}

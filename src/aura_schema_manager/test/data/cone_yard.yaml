# Navigation among obstacles to a goal (Ch. VIII §2.4, digest AS-10 style): a cone and a crate
# the map does not know stand between the start and the goal; only the sonar sees them.
map: open_yard.yaml
units: feet
border: wall
robot_start: {x: 6.0, y: 15.0, yaw_deg: 0.0}
goal: {x: 50.0, y: 15.0}
unmodeled_obstacles:
  - {name: cone, shape: circle, center: [20.0, 15.6], radius: 0.6, height: 3.0}
  - {name: crate, shape: polygon, polygon: [[33, 12], [35, 12], [35, 15], [33, 15]], height: 3.0}

# The Fig. 18 / Table 6 map, Fig. 26's mission: lower left to upper right, with cones the map
# does not know about scattered on the way.
map: ../../../maps/table6_indoor.yaml
units: feet
robot_start: {x: 20.0, y: 20.0, yaw_deg: 45.0}
goal: {x: 380.0, y: 380.0}
unmodeled_obstacles:
  - {name: cone_1, shape: circle, center: [60.0, 60.0], radius: 0.6, height: 3.0}
  - {name: cone_2, shape: circle, center: [150.0, 150.0], radius: 0.6, height: 3.0}
  - {name: cone_3, shape: circle, center: [270.0, 230.0], radius: 0.6, height: 3.0}
  - {name: cone_4, shape: circle, center: [340.0, 360.0], radius: 0.6, height: 3.0}
  - {name: crate, shape: polygon, polygon: [[200, 280], [206, 280], [206, 286], [200, 286]], height: 3.0}

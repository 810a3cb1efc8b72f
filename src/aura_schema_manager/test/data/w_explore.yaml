# Exploration (digest AS-8): a 30 x 20 ft room with three posts.
map: explore_room.yaml
units: feet
border: wall
robot_start: {x: 5.0, y: 10.0, yaw_deg: 0.0}
unmodeled_obstacles:
  - {name: post_a, shape: circle, center: [10.0, 7.0], radius: 1.0, height: 4.0}
  - {name: post_b, shape: circle, center: [20.0, 13.0], radius: 1.5, height: 4.0}
  - {name: post_c, shape: circle, center: [22.0, 5.0], radius: 1.0, height: 4.0}

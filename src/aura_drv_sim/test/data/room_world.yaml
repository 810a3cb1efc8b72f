# Test fixture: start facing the box; nothing moves.
map: room_map.yaml
robot_start: {x: 8.0, y: 5.0, yaw_deg: 0.0}
goal: {x: 18.0, y: 5.0}
unmodeled_obstacles:
  - {name: crate, shape: circle, center: [5.0, 8.0], radius: 0.3, height: 1.0}

# Impatient waiting (digest AS-12): a closed door (a plug across the corridor's mouth) that
# opens at 150 s of simulated time.
map: corridor_room.yaml
units: feet
border: wall
robot_start: {x: 4.0, y: 4.0, yaw_deg: 0.0}
moving_obstacles:
  - {name: door, shape: circle, radius: 4.5, waypoints: [[44.6, 4.0], [50.0, -14.0]], speed: 1.0, loop: false, stop_at_end: true, start_time: 150.0, height: 7.0}

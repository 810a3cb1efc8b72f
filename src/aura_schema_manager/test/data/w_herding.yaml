# Avoidance and herding (digest AS-7): the robot alone in a yard; a person walks up behind it at
# 0.3 ft/s for 37.5 s and stops.
map: big_yard.yaml
units: feet
border: wall
robot_start: {x: 20.0, y: 40.0, yaw_deg: 0.0}
moving_obstacles:
  - {name: person, shape: circle, radius: 0.75, waypoints: [[13.0, 40.0], [24.25, 40.0]], speed: 0.3, loop: false, stop_at_end: true, start_time: 10.0, height: 5.5}

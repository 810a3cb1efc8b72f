# A pedestrian walks straight at the robot across the lawn and does not stop for it: the panic
# monitor's flight reflex (panic-avoid, L2906) must take the robot out of the way, and the
# mission go on to the goal.
map: grass_moat.yaml
units: feet
border: wall
robot_start: {x: 8.0, y: 15.0, yaw_deg: 0.0}
goal: {x: 50.0, y: 15.0}
moving_obstacles:
  - {name: pedestrian, shape: circle, radius: 0.8, waypoints: [[54, 15], [2, 15]], speed: 2.5, loop: false, stop_at_end: true, start_time: 10}

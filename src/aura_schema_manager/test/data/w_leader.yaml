# Follow the leader (digest AS-13): the leader, a 0.75 ft cylinder, starts 4.5 ft ahead of the
# robot, walks 30 ft at 0.3 ft/s, turns 60 degrees left, walks 30 ft more and stops.
map: big_yard.yaml
units: feet
border: wall
robot_start: {x: 10.0, y: 20.0, yaw_deg: 0.0}
moving_obstacles:
  - {name: leader, shape: circle, radius: 0.75, waypoints: [[16.5, 20.0], [46.5, 20.0], [61.5, 45.98]], speed: 0.3, loop: false, stop_at_end: true, start_time: 5.0, height: 5.5}

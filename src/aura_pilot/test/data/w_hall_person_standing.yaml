# Someone stands talking in the middle of the only hallway to room 205 (an 8 ft hall has no room
# for the 3 ft DRV to pass a person) and walks off into room 204 at 240 s. The hall's
# stay-on-path does not yield (L2200-2210): the pilot reports the blockage, no other way leads to
# the goal: the navigator tries the way again and the leg waits on the blockage (L3615) until the
# person has gone.
map: ../../../../maps/lgrc_hallway_indoor.yaml
units: feet
robot_start: {x: 4.0, y: 29.0, yaw_deg: 0.0}
goal: {x: 75.0, y: 47.0}
moving_obstacles:
  - {name: person, shape: circle, radius: 0.8, waypoints: [[50, 29], [60, 29], [60, 18]], speed: 1.5, loop: false, stop_at_end: true, start_time: 240}

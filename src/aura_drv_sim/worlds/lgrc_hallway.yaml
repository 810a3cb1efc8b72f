# The Fig. 12 hallway: from the west end of the hall into room 205. Unmodeled: a cart left against
# the hall's north wall (6.5 ft of the 8 ft hall stay free for the 3 ft DRV), a box inside room
# 205, and a person pacing the hall's east end beyond room 205's door (a hall 8 ft wide has no
# room for the DRV to pass someone), who stops a foot short of the robot.
map: ../../../maps/lgrc_hallway_indoor.yaml
units: feet
robot_start: {x: 4.0, y: 29.0, yaw_deg: 0.0}
goal: {x: 75.0, y: 47.0}
unmodeled_obstacles:
  - {name: cart, shape: polygon, polygon: [[35, 31.5], [38, 31.5], [38, 33], [35, 33]], height: 3.0}
  - {name: box_205, shape: polygon, polygon: [[70, 50], [72, 50], [72, 52], [70, 52]], height: 2.0}
  - {name: trash_can, shape: circle, center: [95.0, 32.0], radius: 0.8, height: 2.5}
moving_obstacles:
  - {name: walker, shape: circle, radius: 0.8, waypoints: [[115, 27], [82, 27]], speed: 1.5, loop: true, yield_distance: 1.0}

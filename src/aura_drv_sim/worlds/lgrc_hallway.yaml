# The Fig. 12 hallway: from the west end of the hall into room 205. Unmodeled: a cart left in the
# hall, a box inside room 205, and a person walking the hall.
map: ../../../maps/lgrc_hallway_indoor.yaml
units: feet
robot_start: {x: 4.0, y: 29.0, yaw_deg: 0.0}
goal: {x: 75.0, y: 47.0}
unmodeled_obstacles:
  - {name: cart, shape: polygon, polygon: [[35, 30], [38, 30], [38, 32], [35, 32]], height: 3.0}
  - {name: box_205, shape: polygon, polygon: [[70, 50], [72, 50], [72, 52], [70, 52]], height: 2.0}
  - {name: trash_can, shape: circle, center: [95.0, 32.0], radius: 0.8, height: 2.5}
moving_obstacles:
  - {name: walker, shape: circle, radius: 0.8, waypoints: [[115, 27], [50, 27]], speed: 1.5, loop: true}

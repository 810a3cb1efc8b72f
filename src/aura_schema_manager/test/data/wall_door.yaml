# A room 60 x 30 ft cut in two by a wall along y = 15 ft with a doorway 6 ft wide at x 20-26 ft
# (Ch. VIII §2.5, Fig. 87; digest AS-11).
name: wall_door
units: feet
frame_id: map
border: [[0, 0], [60, 0], [60, 30], [0, 30]]
obstacles:
  - {name: wall_west, polygon: [[0, 14.5], [20, 14.5], [20, 15], [0, 15]], height: 8.0}
  - {name: wall_east, polygon: [[26, 14.5], [60, 14.5], [60, 15], [26, 15]], height: 8.0}
terrain:
  default: tile
robot: {radius: 1.5, margin: 0.5}

# An 8 ft corridor 40 ft long opening into a room 20 x 48 ft (Ch. VIII §2.6, Fig. 88; digest AS-12).
name: corridor_room
units: feet
frame_id: map
border: [[0, 0], [40, 0], [40, -20], [60, -20], [60, 28], [40, 28], [40, 8], [0, 8]]
obstacles: []
terrain:
  default: tile
robot: {radius: 1.5, margin: 0.5}

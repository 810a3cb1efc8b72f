# A plain hall 8 ft wide and 70 ft long (Ch. VIII §2.3, digest AS-9).
name: hall_plain
units: feet
frame_id: map
border: [[0, 0], [70, 0], [70, 8], [0, 8]]
obstacles: []
terrain:
  default: tile
robot: {radius: 1.5, margin: 0.5}

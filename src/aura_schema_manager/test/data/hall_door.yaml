# A hall 8 ft wide and 70 ft long with a doorway 6 ft wide (x 30-36 ft) in its south wall into a
# room 10 ft deep (Ch. VIII §2.3: hall following, open doorways beside the hall; §3.2 door finding).
name: hall_door
units: feet
frame_id: map
border: [[0, 0], [30, 0], [30, -10], [36, -10], [36, 0], [70, 0], [70, 8], [0, 8]]
obstacles: []
terrain:
  default: tile
robot: {radius: 1.5, margin: 0.5}

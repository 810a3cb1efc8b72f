# An empty room 30 x 20 ft (digest AS-8); its posts are in the world file, unknown to the map.
name: explore_room
units: feet
frame_id: map
border: [[0, 0], [30, 0], [30, 20], [0, 20]]
obstacles: []
terrain:
  default: tile
robot: {radius: 1.5, margin: 0.5}

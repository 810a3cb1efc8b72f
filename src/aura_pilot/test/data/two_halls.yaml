# Two halls round a block of offices, 60 x 30 ft, tile floor: the south hall joins the west end
# to the east end directly, the north hall the long way round.
name: two_halls
units: feet
frame_id: map
border: [[0, 0], [60, 0], [60, 30], [0, 30]]
obstacles:
  - {name: offices, polygon: [[10, 7], [50, 7], [50, 23], [10, 23]], height: 10.0}
terrain:
  default: tile
robot: {radius: 1.5, margin: 0.5}

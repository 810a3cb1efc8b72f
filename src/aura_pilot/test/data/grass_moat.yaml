# A yard cut in two by a lawn from wall to wall: the east half is reachable only across grass.
name: grass_moat
units: feet
frame_id: map
border: [[0, 0], [60, 0], [60, 30], [0, 30]]
obstacles: []
terrain:
  default: concrete
  regions:
    - {name: lawn, type: grass, polygon: [[25, 0], [35, 0], [35, 30], [25, 30]]}
robot: {radius: 1.5, margin: 0.5}

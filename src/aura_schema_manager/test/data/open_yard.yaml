# An empty yard for the schema manager's tests: 60 x 30 ft, concrete, nothing modeled in it.
name: open_yard
units: feet
frame_id: map
border: [[0, 0], [60, 0], [60, 30], [0, 30]]
obstacles: []
terrain:
  default: concrete
robot: {radius: 1.5, margin: 0.5}

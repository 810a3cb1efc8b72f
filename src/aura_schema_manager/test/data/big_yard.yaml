# An empty yard 100 x 80 ft for the follow-the-leader and herding runs.
name: big_yard
units: feet
frame_id: map
border: [[0, 0], [100, 0], [100, 80], [0, 80]]
obstacles: []
terrain:
  default: concrete
robot: {radius: 1.5, margin: 0.5}

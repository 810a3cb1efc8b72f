# Test fixture: a 20 x 10 m room with a box 4 m ahead of the robot's start, concrete floor.
name: test_room
units: meters
border: [[0, 0], [20, 0], [20, 10], [0, 10]]
obstacles:
  - {name: box, height: 2.0, polygon: [[12, 4], [13, 4], [13, 6], [12, 6]]}
terrain:
  default: concrete

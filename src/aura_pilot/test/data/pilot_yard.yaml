# A concrete yard 80 x 50 ft with a building in the middle and a gravel path along its south:
# the route from west to east goes round the building; the pilot picks schemas per leg.
name: pilot_yard
units: feet
frame_id: map
border: [[0, 0], [80, 0], [80, 50], [0, 50]]
obstacles:
  - {name: building, polygon: [[30, 12], [45, 12], [45, 38], [30, 38]], height: 20.0}
terrain:
  default: concrete
  regions:
    - {name: gravel_path, type: gravel, polygon: [[25, 2], [50, 2], [50, 9], [25, 9]]}
robot: {radius: 1.5, margin: 0.5}

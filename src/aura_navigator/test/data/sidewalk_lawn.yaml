# A concrete sidewalk 6 ft wide across a lawn, 70 x 30 ft: the way from west to east (a copy of aura_pilot's, for local_plan.test).
name: sidewalk_lawn
units: feet
frame_id: map
border: [[0, 0], [70, 0], [70, 30], [0, 30]]
obstacles: []
terrain:
  default: grass
  regions:
    - {name: sidewalk, type: concrete, polygon: [[0, 12], [70, 12], [70, 18], [0, 18]]}
robot: {radius: 1.5, margin: 0.5}

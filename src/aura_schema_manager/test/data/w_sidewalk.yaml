# Fig. 49: a sidewalk 6 ft wide along y = 40 ft blocked across its width by a crate (a little
# off centre) that no map holds (digest AS-4).
map: big_yard.yaml
units: feet
border: wall
robot_start: {x: 10.0, y: 40.0, yaw_deg: 0.0}
unmodeled_obstacles:
  - {name: crate, shape: polygon, polygon: [[30, 37], [33, 37], [33, 45], [30, 45]], height: 4.0}

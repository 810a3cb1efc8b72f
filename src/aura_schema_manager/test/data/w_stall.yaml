# Fig. 50: a box 10 ft wide square across the straight line to the goal; move-to-goal and avoid balance in
# front of it (a potential-field minimum) until noise breaks the symmetry (digest AS-3).
map: big_yard.yaml
units: feet
border: wall
robot_start: {x: 10.0, y: 40.0, yaw_deg: 0.0}
goal: {x: 60.0, y: 40.0}
unmodeled_obstacles:
  - {name: box, shape: polygon, polygon: [[30, 35], [32, 35], [32, 45], [30, 45]], height: 4.0}

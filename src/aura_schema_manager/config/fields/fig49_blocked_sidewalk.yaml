# Fig. 49a: a sidewalk blocked across its width (digest AS-4): move-ahead + stay-on-path +
# avoid-static-obstacle. Without the yield of Fig. 49b the robot stops in a dead spot in front
# of the obstacle (the field's zero).
title: "Fig. 49a: blocked sidewalk, before stay-on-path yields"
units: units
area: {x: [0, 40], y: [-20, 20], step: 1.25}
schemas:
  - {type: move_ahead, heading_deg: 0, gain: 1.0}
  - {type: stay_on_path, from: [0, 0], to: [200, 0], width: 10, gain: 1.0, off_path_gain: 2.0}
  - {type: avoid_static_obstacle, centre: [20, 0.5], radius: 5.5, sphere: 9, gain: 2.0}
trajectory: {start: [0, 0], steps: 60}

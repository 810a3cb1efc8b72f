# Fig. 48d: move-to-goal + stay-on-path + two avoid-static-obstacle SIs, with the path the
# point robot takes (1 unit per 1 s step, L2360). Parameters as the digest's AS-5 proposal.
title: "Fig. 48d: move-to-goal + stay-on-path + 2 avoid-static-obstacle"
units: units
area: {x: [0, 64], y: [0, 64], step: 2}
schemas:
  - {type: move_to_goal, goal: [58, 6], gain: 1.0}
  - {type: stay_on_path, from: [6, 58], to: [58, 6], width: 12, gain: 1.0, off_path_gain: 2.0}
  - {type: avoid_static_obstacle, centre: [22, 44], radius: 2.5, sphere: 6.5, gain: 1.5}
  - {type: avoid_static_obstacle, centre: [40, 22], radius: 2.0, sphere: 6.0, gain: 1.5}
trajectory: {start: [6, 58], steps: 200}

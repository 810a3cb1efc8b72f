# Fig. 50: a head-on approach stalls at the equilibrium d* = S - (G_goal/G_obs)(S - R) = 3.25
# in front of the obstacle; noise (gain 0.3, a new direction every 5 steps) lets the robot slide
# round it (digest AS-3).
title: "Fig. 50: head-on stall broken by noise"
units: units
area: {x: [0, 32], y: [-16, 16], step: 1}
schemas:
  - {type: move_to_goal, goal: [30, 0], gain: 1.0}
  - {type: avoid_static_obstacle, centre: [15, 0], radius: 1.5, sphere: 5, gain: 2.0}
  - {type: noise, gain: 0.3, persistence: 5, seed: 3}
trajectory: {start: [0, 0], steps: 200}

# Fig. 47a: an isolated avoid-static-obstacle field (L2366-2384). The Ch. V simulator: 64 x 64
# units, 1 unit/s, arrows capped at 2.0 (L2360). Gains and spheres are not given in the text.
title: "Fig. 47a: avoid-static-obstacle (R 4, S 12, G 1)"
units: units
area: {x: [0, 64], y: [0, 64], step: 2}
schemas:
  - {type: avoid_static_obstacle, centre: [32, 32], radius: 4, sphere: 12, gain: 1.0}

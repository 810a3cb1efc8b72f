# cartographer defaults. Lengths in metres; the text's values (feet) beside them.
# Growth distance d = robot_radius + safety_margin (L1412); negative = the map file's values
# (default 1.5 ft radius, L4359, and 0.5 ft margin).
robot_radius: -1.0
safety_margin: -1.0
corner: arc              # arc (exact Minkowski arc, beyond the text) | extend | chop (Fig. 17, L1414)
arc_tolerance: 0.01      # m: the arc's circumscribing segments stay within 1 cm of it
split: most              # concave-vertex mode, the text's choice (L1474)
victim: opposite         # split-partner mode, the text's choice (L1474)
multi_terrain: true      # build each terrain region separately (Fig. 33)
nearby_distance: 3.048   # m (10 ft): "other" meadows of the STM query (digest A25)
# STM's sonar grid takes a sensor's reading in once per viewpoint: not again from within 5 cm and
# 2 degrees of where its last admitted reading came from, reading within 5 cm of it (beyond the
# text; 0 takes every reading in). Standing still, the same reading scan after scan was counted
# as new evidence every time.
stm_viewpoint_gate: 0.05        # m
stm_viewpoint_gate_angle: 0.035 # rad
stm_viewpoint_gate_range: 0.05  # m

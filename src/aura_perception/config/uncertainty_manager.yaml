# The uncertainty manager (Ch. VII): the spatial uncertainty map and the most likely pose in it.
# In the text's units where it gives them; converted once at load.
k_sigma: 3                   # L3084: the map holds the robot to 95-99% (2 or 3 sigma; digest G2)
initial_uncertainty_ft: 1.0  # L3886: the start is known to +-1 ft
initial_heading_deg: 2.0     # the start heading's uncertainty (not in the text)
lost_area_ft2: 400           # L3257: lost when the map's area exceeds this (digest G12)
lost_missed: 3               # L3257: ... or when predicted landmarks go unseen in this many frames in a row (G12)
vision_latency: 0.2          # s: a frame's identifications act this long after the frame (not in the text)
mode: filter                 # filter: a Kalman filter's pose inside the map (beyond the text); sum: the map's centre (L3090)
sum_margin_ft: 0.25         # added to an identification's distance tolerance when the map is sliced (not in the text)
sum_margin_deg: 0.5         # ... and to its angle tolerance: the map's 95-99% (L3084) against the finder's small biases
suspect_after: 3             # rejections in a row that mark a landmark misidentified (L3337)
lockstep_input_timeout: 2.0  # s (wall) a lockstep tick waits for a frame's identifications
memory_period: 1.0           # s (simulated) between copies of the state a respawned manager takes up (0: none; not in the text)

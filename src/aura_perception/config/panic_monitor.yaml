# The panic processes (Ch. VI §6.2). SI units; the text's figures beside them.
stop_range: 0.6096      # m = 2 ft: panic-stop in the direction of motion (L2902)
release_margin: 0.05    # m: the reading must clear stop_range by this to release (not in the text)
sector: 0.2618          # rad = 15 deg either side: the three leading sonars (digest ch6 A26)
blockage_range: 1.0668  # m = 3.5 ft: any leading sonar below it signals a blockage (L3967)
moving_speed: 0.02      # m/s: slower than this the robot is standing
avoid: true             # panic-avoid ("flight", L2906)
ttc: 5.0                # s: time to contact that triggers it (digest ch6 A27; the text gives none)
confirm_scans: 3        # consecutive confirming scans (A27)
closing_speed: 0.061    # m/s = 0.2 ft/s: the object's own approach speed at least this (A27)
max_closing_speed: 3.0  # m/s: faster is a range jump as the ring turns, not an approach (not in the text)
avoid_distance: 0.9144  # m = 3 ft run sideways (not in the text)
command_timeout: 1.0    # s: a motor command older than this says nothing of the intended direction

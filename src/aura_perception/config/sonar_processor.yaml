# The sonar processor (Ch. VI §3): find-obstacle tracks and the door finder. SI units.
ring_radius: 0.4572         # m: transducer faces on the 1.5 ft rim (drv.urdf)
cluster_gap: 0.3048         # m: 1 ft between neighbouring beams' points joins them (not in the text)
max_span: 0.6096            # m: 2 ft, the longest piece one object covers: walls become rows of small obstacles
point_radius: 0.0762        # m: 0.25 ft given to a single return
match_distance: 0.3048      # m: 1 ft gate for matching a return to a track
rise: 0.3                   # certainty += rise (1 - certainty) per consistent scan: 70% on the 4th (Fig. 51)
decay_seen_through: 0.5     # per scan a beam sees past the track ("absence tells more", digest ch6 §6.5)
decay_unseen: 0.05          # per scan no beam covers it
drop: 0.05                  # forgotten below this certainty
max_track_range: 7.7724     # m: 25.5 ft, the sonar's reach
velocity_window: 8          # scans the velocity is fitted over
max_speed: 1.5              # m/s: faster apparent motion is a mismatch
door_wall_max: 2.4384       # m: 8 ft, a wall for the door finder
door_jump: 0.6096           # m: 2 ft, "a large sonar reading increase" (L2844)
door_min_width: 0.9144      # m: 3 ft
door_max_width: 3.6576      # m: 12 ft
door_merge_distance: 0.9144 # m: the same door seen again

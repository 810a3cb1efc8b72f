# The landmark finder (Ch. VII §5, App. C): find-landmark SIs, the Expecter, the Fast Line Finder.
# Pixels are the processed 256 x 256 image's (L2888).
window_margin: 12          # px around the expected image for the FLF to build its lines (Fig. 77)
lost_margin_scale: 2.0     # windows widened this much when the robot is lost (L3257)
pixel_tolerance: 3.0       # px a found line may lie from the true one (digest G9: 3 px in simulation)
ltm_tolerance: 0.05        # m: a landmark's position uncertainty in LTM (digest G10)
end_shortfall: 6.0         # px a found line may stop short of the landmark's end (a junction; not in the text)
bucket_width_deg: 40       # L3739: "a 40 degree range for line orientation proved more than adequate"
max_angle_deg: 10          # a line may lean this much more than expected and still be the landmark's
min_length: 12             # px: shorter lines are texture
min_visible_fraction: 0.4  # of the landmark's expected visible length (digest A12: 40%)
max_range: 25.0            # m: activation range of a landmark that gives none (L3284)
min_range: 1.0             # m: nearer, the landmark fills the image
miss_range: 10.0           # m: a landmark nearer than this, wholly in view and not found, is missed (L3257)
ground_range: 12.0         # m: a ground line is read no farther than this (far pixels place it badly)
min_ground_length: 1.0     # m of ground a Class III line must span
rise: 0.5                  # SI activation += rise (1 - activation) per sighting (L3331: confirmed over frames)
decay: 0.5                 # activation *= 1 - decay per frame searched in vain
default_threshold: 0.7     # certainty to identify when the SI gives none (Fig. 51's 70%)
magnitude_threshold: 6.375 # FLF gradient threshold, grey levels per px (digest A2: 5% of a full step)
min_region_pixels: 10      # FLF: smaller line-support regions are insignificant (digest A4)
smooth_sigma: 0.0          # FLF pre-smoothing, px (digest A1)
lockstep_input_timeout: 2.0  # s (wall) a lockstep frame waits for the map of its instant
refuse_repeated_frames: true # a frame that repeats the one before bit for bit (a frozen camera) identifies nothing (beyond the text)
gate_sigmas: 3.0           # a line this many sigmas from the pose filter's prediction is not the landmark (beyond the text)
max_gate_deg: 6.0          # a post or corner whose bearing the filter predicts no better is not identified (beyond the text)

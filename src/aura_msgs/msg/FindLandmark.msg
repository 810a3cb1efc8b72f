# One find-landmark schema instantiation (L3299-3307): a landmark to watch for on this leg, with
# its activation criteria (L3284). It hibernates until the robot may be within them.
string id                             # the SI's id
string landmark                       # LTM label (MeadowMap.landmarks[].name)
float64 certainty_threshold           # 0-1: an identification needs this much support (L2180)
float64 min_range                     # m: nearest recognition distance; 0 when none
float64 max_range                     # m: farthest recognition distance; 0 when none
bool has_view_heading                 # acceptable viewpoints given
float64 view_heading_min              # rad, map frame: robot headings counter-clockwise from min ...
float64 view_heading_max              # ... to max

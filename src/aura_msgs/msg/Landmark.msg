# A landmark of long-term memory (L3282-3293). Positions are exact by assumption (L2992).
string name                           # symbolic label, e.g. LAMPPOST_107
string landmark_class                 # symbolic class, e.g. vertical_line, lamppost, fire_hydrant, road_edge
uint8 CLASS_I = 1                     # vertical line cut off by the image top: gives a bearing ray
uint8 CLASS_II = 2                    # point feature of known height and position
uint8 CLASS_III = 3                   # long line on the ground plane (road edge)
uint8 uncertainty_class               # CLASS_I, CLASS_II or CLASS_III; 0 when not stated
geometry_msgs/Point position          # m, map frame (z = base of the landmark above the datum)
float64 height                        # m above its base; 0 when not stated
float64 min_recognition_distance      # m; 0 when not stated
float64 max_recognition_distance      # m; 0 when not stated (no limit)
float64 radius                        # m: a lamppost's or pole's radius; 0 when not stated
geometry_msgs/Point[] segment         # m, map frame: a Class III path edge's two ends (empty otherwise)
string obstacle                       # a building corner's obstacle (the vertex it stands on); '' otherwise
bool has_view_heading                 # true when acceptable viewpoints are given (L3284)
float64 view_heading_min              # rad, map frame: robot headings counter-clockwise from min ...
float64 view_heading_max              # ... to max see the landmark

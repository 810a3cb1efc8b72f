# Long-term memory: the meadow map (L1401, L1504). Published latched by the cartographer.
Header header                         # frame_id: map
string name                           # name of the map file it was built from
string source_file                    # path of that map file
float64 robot_radius                  # m, r used to build the configuration space
float64 safety_margin                 # m, m used to build the configuration space
Meadow[] meadows
TransitionZone[] transition_zones
Landmark[] landmarks
Place[] places
geometry_msgs/Polygon border          # m, map frame: the original (ungrown) border
geometry_msgs/Polygon[] obstacles     # m, map frame: the original (ungrown) modeled obstacles

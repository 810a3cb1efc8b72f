# Long-term memory: the meadow map (L1401, L1504). Published latched by the cartographer.
Header header                         # frame_id: map
string name                           # name of the map file it was built from
string source_file                    # path of that map file
float64 robot_radius                  # m, r used to build the configuration space
float64 safety_margin                 # m, m used to build the configuration space
Meadow[] meadows                      # every meadow; Meadow.id is its index here
TransitionZone[] transition_zones     # every transition zone between terrains
Landmark[] landmarks                  # every landmark of the map (m, map frame)
Place[] places                        # named goals of the map (m, map frame)
geometry_msgs/Polygon border          # m, map frame: the original (ungrown) border
geometry_msgs/Polygon[] obstacles     # m, map frame: the original (ungrown) modeled obstacles
string[] obstacle_names               # name of each obstacle, in the order of obstacles
string[] terrain_types                # every terrain type of the map ...
float64[] terrain_traversability      # ... and its traversability factor from the map file (L1890)
# What the meadows were built from and how, so that a consumer can build them again with changes
# (the navigator's local path reorientation adds STM's obstacles and re-decomposes, L2057-2063):
string default_terrain                # terrain type outside every region
TerrainRegion[] terrain_regions       # the map file's terrain regions, in file order
string corner                         # arc | extend | chop (Fig. 17)
float64 arc_tolerance                 # m (corner arc)
string split                          # most | least | first (concave-vertex choice, Fig. 20)
string victim                         # opposite | leftmost | rightmost (split partner, Fig. 21)
bool multi_terrain                    # true: each terrain region built separately (Fig. 33)

# A meadow: a convex polygon of free configuration space with its terrain data (L1365, L1518-1531).
int32 id                              # index in MeadowMap.meadows
geometry_msgs/Point[] polygon         # m, map frame, counter-clockwise, convex, not closed (last != first)
MeadowEdge[] edges                    # edges[i] runs from polygon[i] to polygon[(i+1) % n]
string terrain                        # terrain type; for a transition zone "A|B"
float64 traversability                # ease of passage, >= 1 is harder (L1860); +inf when impassable
bool impassable                       # true when the mission planner made this terrain impassable (L1070)
TerrainStats terrain_stats            # Table 3 figures for this terrain (empty for transition zones)
float64 unmodeled_obstacle_density    # expected unmodeled obstacles per m^2 (L1573); 0 when unknown
bool transition_zone                  # true for a transition-zone meadow (L1825)
int32[] visible_landmarks             # indices into MeadowMap.landmarks visible from this meadow (L3280)

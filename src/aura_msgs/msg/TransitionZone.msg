# A transition zone between two terrains (L1825-1858): a rectangle 2r + 2m wide whose two
# grown-border sides are passable; the rectangle's other sides are impassable and the corners
# cut off are forbidden zones.
int32 meadow_id                       # the transition zone's own meadow in MeadowMap.meadows
string terrain_a                      # terrain on one side
string terrain_b                      # terrain on the other side
int32 meadow_a                        # meadow of terrain_a it links to
int32 meadow_b                        # meadow of terrain_b it links to
geometry_msgs/Point shared_edge_start # m, map frame: the original (ungrown) shared terrain border
geometry_msgs/Point shared_edge_end   # m, map frame
float64 width                         # m, 2r + 2m
geometry_msgs/Polygon[] forbidden_zones   # m, map frame: corner areas off-limits to the planner

# One side of a meadow (L1445). Passable edges come from splits, obstacle-attachment links and
# transition-zone links; border and obstacle sides are impassable.
geometry_msgs/Point start             # m, map frame (counter-clockwise order around the meadow)
geometry_msgs/Point end               # m, map frame
bool passable                         # true when the robot may cross this side
int32 neighbor                        # id of the meadow on the other side of a passable edge; -1 otherwise
int32 start_original_vertex           # index of the original (ungrown) map vertex start came from; -1 if none
int32 end_original_vertex             # same for end

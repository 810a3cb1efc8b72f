# One piecewise-linear leg of a global route (L1028).
uint32 index                          # position in the route, from 0
geometry_msgs/Point start             # m, map frame
geometry_msgs/Point end               # m, map frame
int32[] meadows                       # LTM meadow ids the leg crosses, in order
string terrain                        # terrain of the leg (of its first meadow); "A|B" across a transition zone
bool crosses_transition_zone          # true when the leg crosses a transition zone
float64 length                        # m
float64 cost                          # length x traversability, m
float64 width                         # m, the width of the way the leg runs along (hall / sidewalk / path): narrowest free extent across the leg within its terrain, walls to walls (C-space width + 2(r+m)), at most 1000

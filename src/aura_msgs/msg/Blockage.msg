# Notice of a blockage from a panic process to the higher levels (F26, L2902-2904, L3967).
Header header                         # frame_id: base_link
string source                         # name of the panic process that saw it
int32[] sonars                        # indices of the transducers that saw it
float64 min_range                     # m
geometry_msgs/Point position          # m, in header frame: where the nearest echo came from

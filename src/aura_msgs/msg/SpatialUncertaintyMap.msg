# The spatial uncertainty map (L3078-3094): a convex polygon that holds the robot with a fixed
# probability, its most likely point, and a compass wedge.
Header header                         # frame_id: map
geometry_msgs/Point[] polygon         # m, map frame, convex, counter-clockwise
geometry_msgs/Point center            # m, map frame: the most likely position
float64 heading                       # rad, map frame: the most likely heading
float64 cw_limit                      # rad >= 0, clockwise extent of the wedge from heading
float64 ccw_limit                     # rad >= 0, counter-clockwise extent of the wedge from heading
float64 k_sigma                       # number of standard deviations contained (2 or 3, L3084)
string terrain                        # terrain whose statistics were applied last
float64 area                          # m^2 of the polygon
bool lost                             # the robot is lost: the polygon is over its area limit or predicted landmarks went unseen (L3257)
uint32 fixes                          # identifications that reduced the map so far
uint32 rejections                     # identifications rejected as contradicting it so far
uint32 lost_events                    # times the robot has declared itself lost so far
string[] suspect_landmarks            # landmarks whose identifications kept contradicting the map (misidentified, L3337)
float64[9] covariance                 # of the most likely pose (x m, y m, heading rad), row-major, from the pose filter; zeros without it (beyond the text)

# An obstacle a perceptual process believes in (F23).
Header header                         # frame_id of position (map or odom)
uint32 id                             # track id, stable while the obstacle is tracked
geometry_msgs/Point position          # m, centre of the obstacle
float64 radius                        # m, radius of a disk that encloses it
geometry_msgs/Polygon polygon         # m, outline when known (may be empty)
float64 certainty                     # 0..1, rises with consistent returns and decays without them
uint32 observations                   # number of returns that supported it
geometry_msgs/PoseStamped observer_pose   # pose of the robot at the scan that last saw it
geometry_msgs/Vector3 velocity        # m/s in header.frame_id, estimated from the track (zero when static)

# One identification of a landmark in one camera frame (L3325-3395), posted by its find-landmark
# SI: what the image says of where the robot was when the frame was taken, relative to the robot.
string landmark                       # LTM label, e.g. LAMPPOST_108
uint8 uncertainty_class               # Landmark.CLASS_I, CLASS_II or CLASS_III: the reduction it allows
bool tracking                         # false: discovered in this frame; true: tracked from earlier frames
float64 strength                      # length x mean gradient magnitude of the lines used (L3331)
geometry_msgs/Point sensor            # m, base_footprint frame: the optical centre it was seen from
# Class I and II: the landmark's bearing from the sensor, relative to the robot's heading.
float64 bearing                       # rad, counter-clockwise positive
float64 bearing_tolerance             # rad, half-width of the band that holds the true bearing
# Class II: the range from the sensor (from the visible end of a vertical line of known height).
float64 range_min                     # m; 0 when not measured
float64 range_max                     # m; 0 when not measured
# Class III: the sensor's signed distance from the mapped ground line (positive to the left of the
# line's first-to-second end) and the line's direction relative to the robot's heading.
float64 line_distance                 # m
float64 line_distance_tolerance       # m
float64 line_angle                    # rad
float64 line_angle_tolerance          # rad
float32[] image_lines                 # the image lines used: u1, v1, u2, v2 per line, pixels (processed image)

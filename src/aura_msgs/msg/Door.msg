# A wall opening found by the sonar door finder (Ch. VI §3.2, L2844-2848): the wall seen on one
# side, a large rise in the wall-side reading where the door begins, a marked drop where the wall
# comes back; the door is the midpoint of the two wall ends.
Header header                         # frame_id of the points (odom)
geometry_msgs/Point first_end         # m, end of the wall before the opening
geometry_msgs/Point second_end        # m, end of the wall after it
geometry_msgs/Point center            # m, midpoint of the two ends ("split the difference")
float64 width                         # m, distance between the ends
float64 heading                       # rad, the direction through the door, away from the robot's side of the wall
uint8 LEFT = 0
uint8 RIGHT = 1
uint8 side                            # the side of the robot the wall was on

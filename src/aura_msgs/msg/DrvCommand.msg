# One primitive of the Denning DRV command set (Appendix B, L4373-4482), SI units.
Header header
uint8 MOVE = 0                        # move(distance, velocity, acceleration)
uint8 DRIVE = 1                       # drive(velocity, acceleration): drive until told otherwise
uint8 STOPDRIVE = 2                   # smooth stop of the drive axis
uint8 KILLDRIVE = 3                   # emergency stop of the drive axis
uint8 TURN = 4                        # turn(angle, angular_velocity, angular_acceleration)
uint8 STEER = 5                       # steer(angular_velocity, angular_acceleration)
uint8 STOPSTEER = 6                   # smooth stop of the steering axis
uint8 KILLSTEER = 7                   # emergency stop of the steering axis
uint8 STOP = 8                        # stop both axes
uint8 HOME = 9                        # home the wheels to the body's reference orientation
uint8 SETXY = 10                      # set the encoder position to (x, y, heading)
uint8 INITXY = 11                     # set x = y = heading = 0
uint8 command                         # one of the primitives above
float64 distance                      # m (MOVE)
float64 velocity                      # m/s (MOVE, DRIVE)
float64 acceleration                  # m/s^2 (MOVE, DRIVE); 0 = vehicle default
float64 angle                         # rad, counter-clockwise positive (TURN)
float64 angular_velocity              # rad/s (TURN, STEER)
float64 angular_acceleration          # rad/s^2 (TURN, STEER); 0 = vehicle default
float64 x                             # m, odom frame (SETXY)
float64 y                             # m, odom frame (SETXY)
float64 heading                       # rad, odom frame (SETXY)

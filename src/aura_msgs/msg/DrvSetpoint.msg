# What the vehicle interface asks of the DRV's motor controllers each control period (F29):
# drive velocity and steering rate, reached under the controllers' acceleration limits.
Header header                         # stamp: the control period it answers (lockstep)
float64 drive_velocity                # m/s, along the wheels' heading
float64 steer_rate                    # rad/s, counter-clockwise positive
bool emergency_stop                   # killdrive + killsteer: both axes stop at once

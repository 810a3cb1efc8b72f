# Motor controller status (F30; App. B drivestat/steerstat, drivepos/steerpos, drivevel/steervel).
Header header
float64 drive_position                # m travelled by the drive axis since start (encoder)
float64 steer_position                # rad, steering axis angle (encoder), unwrapped
float64 drive_velocity                # m/s
float64 steer_velocity                # rad/s
bool drive_moving                     # drivestat: the drive axis is executing a motion
bool steer_moving                     # steerstat: the steering axis is executing a motion
bool panic_active                     # a panic command holds the vehicle
bool deadman_stopped                  # stopped because motor commands ceased
string active_primitive               # name of the primitive being executed ('' when idle)
uint32 refused_commands               # motor commands refused (non-finite, or beyond the DRV's limits) since start
string last_refusal                   # why the last one was refused ('' when none was)

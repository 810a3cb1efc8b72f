# drv_sim defaults. The text gives no accelerations or top speeds for the DRV (digest ch5
# sec. 5.1); its experiments ran at 0.3-0.4 ft/s (L3589). SI units.
physics_step: 0.002          # s, fixed ODE step
clock_period: 0.01           # s of simulated time between /clock messages
odom_rate: 50.0              # Hz (simulated) of odom, drv/encoders, ground truth, joint_states
max_speed: 0.6               # m/s (about 2 ft/s)
max_accel: 0.5               # m/s^2
max_steer_rate: 1.57         # rad/s (90 deg/s)
max_steer_accel: 3.0         # rad/s^2
setpoint_timeout: 0.25        # s (simulated) without a setpoint on drv/cmd before the drive stops itself
lockstep_timeout: 5.0        # s of wall time before a silent consumer is given up on
lockstep_topics: [drv/cmd]   # consumers whose answer (a header stamp >= t) lockstep waits for
publish_map_to_odom: true    # the start pose of the world file as map -> odom

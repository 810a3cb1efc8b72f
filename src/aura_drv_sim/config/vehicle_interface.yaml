# vehicle_interface defaults, SI units.
deadman_timeout: 0.5         # s without a motor command before the vehicle stops
max_speed: 0.6               # m/s, as drv_sim
max_accel: 0.5               # m/s^2, trapezoid of move()
max_steer_rate: 1.57         # rad/s
max_steer_accel: 3.0         # rad/s^2, trapezoid of turn()
heading_gain: 2.0            # 1/s: steering rate per rad of heading error of the motor vector

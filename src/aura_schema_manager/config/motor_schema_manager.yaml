# The motor schema manager and move-robot (Ch. V). SI units; the text's figures beside them.
control_rate: 10.0     # Hz of schema evaluation (the 1987 VAX took 2-3 s per sonar cycle, L3589; digest §8.8)
v_unit: 0.09144        # m/s per normal velocity unit: 0.3 ft/s (L3589; digest §8.6)
v_max: 0.12192         # m/s: 0.4 ft/s, the HARV's top speed in the obstacle runs (L3589)
v_max_norm: 2.0        # normal units: the Ch. V cap (L2360; digest §8.23)
stall_speed: 0.00914   # m/s: 0.1 normal units, a potential-field minimum below it (digest §8.17: below
                       # the 0.14 of a normal run; above the jitter sonar noise gives a balanced sum)
stall_time: 2.5        # s below it before a stall is reported: one HARV sonar cycle (L3589)
scan_max_age: 1.0      # s: older sonar scans are not used (digest §8.8)
robot_frame: base_footprint
map_frame: map
display_rate: 10.0     # Hz: aura/schema_markers (rviz) at most this often (0: every cycle), only while someone listens
poll_thread: true      # on the wall clock, the control loop runs on roscpp's poll thread: one wake-up a
                       # cycle (false: on the main thread with a ros::Rate; simulated time always is)

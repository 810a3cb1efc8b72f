# The blocked sidewalk over a failing radio: from 10 s on, the link that carries the host's
# setpoints to the drive loses a fifth of them and delivers the rest half a second late. The
# drive's watchdog stops it whenever setpoints stay away for its timeout; the robot must still
# pass the crate, its panic stops arriving late.
map: sidewalk_lawn.yaml
units: feet
border: open
robot_start: {x: 4.0, y: 15.0, yaw_deg: 0.0}
goal: {x: 64.0, y: 15.0}
unmodeled_obstacles:
  - {name: crate, shape: polygon, polygon: [[33, 13.5], [36, 13.5], [36, 17.5], [33, 17.5]], height: 3.5}
sensor_faults:
  - {link: commands, fault: lossy, drop: 0.2, delay: 0.5, from: 10}

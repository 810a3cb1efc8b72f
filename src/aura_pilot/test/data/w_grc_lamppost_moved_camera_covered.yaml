# Long-term memory is wrong and the camera goes blind on the GRC sidewalk: LAMPPOST_108 stands
# 3 ft south of where the map has it (a landmark whose position is off, L3457), the lens is
# covered for a minute of the drive, and later the camera freezes for 40 s (it sends its last
# frame again and again). The robot must refuse what the moved lamppost says, stop and look about
# when it no longer sees what it expects (L3257), take nothing from the stale frames, and still
# arrive.
map: ../../../../maps/umass_grc_outdoor.yaml
border: open
units: feet
robot_start: {x: 130.0, y: 118.0, yaw_deg: 0.0}
goal: {x: 215.0, y: 117.0}
landmark_offsets: {LAMPPOST_108: [0.0, -3.0]}
camera_covered: [[60.0, 120.0]]
sensor_faults:
  - {camera: camera, fault: frozen, from: 180.0, to: 220.0}

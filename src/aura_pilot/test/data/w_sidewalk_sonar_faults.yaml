# The blocked sidewalk with a failing sonar ring: the front transducer sticks at 0.9 ft (the
# Polaroid's minimum) from 20 s on, the one at 90 degrees never hears an echo, and bank 2 (every
# third transducer) goes dead at 120 s. The robot must find the stuck one and not freeze on it,
# and still pass the crate with what is left of the ring.
map: sidewalk_lawn.yaml
units: feet
border: open
robot_start: {x: 4.0, y: 15.0, yaw_deg: 0.0}
goal: {x: 64.0, y: 15.0}
unmodeled_obstacles:
  - {name: crate, shape: polygon, polygon: [[33, 13.5], [36, 13.5], [36, 17.5], [33, 17.5]], height: 3.5}
sensor_faults:
  - {sonar: 0, fault: stuck, range: 0.9, from: 20}
  - {sonar: 6, fault: max}
  - {bank: 2, fault: dead, from: 120}

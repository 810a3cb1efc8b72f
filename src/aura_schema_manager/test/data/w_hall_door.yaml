# Hall following with a heading error of +45 degrees (into the north wall), past an open doorway
# on the right that the sonar door finder should report (Ch. VIII §2.3; L2844-2848).
map: hall_door.yaml
units: feet
border: wall
robot_start: {x: 4.0, y: 5.0, yaw_deg: 0.0}

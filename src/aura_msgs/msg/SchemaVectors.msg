# Every active SI's vector and their sum, one message per control cycle (for rviz and tests).
Header header                         # frame_id: base_link
SchemaVector[] vectors                # one per SI, active or waiting
geometry_msgs/Vector3 sum             # m/s, base_link, before bounding to vehicle limits

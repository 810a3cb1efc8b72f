# The summed, bounded velocity vector from move-robot to the vehicle interface (F28, L2221).
# A synchro-drive steers its wheels toward the vector and drives at its magnitude.
Header header                         # frame_id: base_link
geometry_msgs/Vector3 velocity        # m/s, base_link frame (x ahead, y left, z = 0)
float64 max_turn_rate                 # rad/s, steering-rate bound for this command; 0 = vehicle default

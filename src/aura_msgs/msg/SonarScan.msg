# One full ring scan of the 24 Polaroid transducers (F19; L2826, L2892).
Header header                         # stamp: start of the scan; frame_id: base_link
float32[] ranges                      # m, one per transducer 0..23; max_range when no echo
float32[] angles                      # rad, bearing of each transducer in base_link (0 = ahead, CCW)
float32[] time_offsets                # s after header.stamp at which each transducer fired (banks of 8)
float32 min_range                     # m, 0.9 ft: a reading of min_range means imminent collision
float32 max_range                     # m, 25.5 ft
float32 resolution                    # m, 0.1 ft quantization
float32 field_of_view                 # rad, full width of each cone
geometry_msgs/PoseStamped pose        # pose of base_link in odom when the scan was taken
float32 scan_period                   # s from this scan's start to the next one's (0: unknown); the scan goes out
                                      # when its last bank has fired, at stamp + max(time_offsets)

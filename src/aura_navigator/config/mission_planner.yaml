# The mission planner (L2037-2039): the commander's interface; these are its blackboard
# parameters (F4, L1009), posted on aura/mission_params for the navigator and pilot.
robot_frame: base_footprint
map_frame: map
search: a1               # the navigator's A* variant unless a goal says otherwise (L1569)
max_velocity: 0.12192    # m/s = 0.4 ft/s, the HARV's speed in the obstacle runs (L3589)
max_acceleration: 0.3048 # m/s^2 = 1 ft/s^2 (not in the text)
slide_margin: 0.3048     # m = 1 ft (Fig. 26, L1705)
service_timeout: 5.0     # s to wait for the navigator
pose_timeout: 1.0        # s to wait for the robot's pose (tf)

# The navigator (Ch. IV §4-5). SI units; the text's figures beside them.
search: a1            # a1 | a3 (L1565); A*-1 when computing fast matters, A*-3 when traversing fast does (L1569)
improve: true         # the 1987 path improvement (Fig. 24, L1591-1593; Fig. 35 on multi-terrain maps)
funnel: false         # beyond the text: exact shortest path inside the chosen channel instead
slide_margin: 0.3048  # m = 1 ft: tautness stops this short of a passable edge's ends (Fig. 26, L1705, L1710)
triad_margin: -1.0    # m: A*-3 set-back from the ends; negative = slide_margin (digest A13)
relax: true           # hill-climbing relaxation of transition-zone crossings (L1872)
relax_step: 0.9144    # m = 3.0 ft, "about the diameter of the robot" (L4359)
planner: aura        # aura (the 1987 navigator) | rrtstar | prmstar (OMPL, same collision checking; beyond the text)
ompl_time: 0.5        # s: the OMPL planners' fixed budget
max_replans: 5        # global replans after failed legs before the mission fails (not in the text)
robot_frame: base_footprint   # the robot's pose for replanning: tf map -> this frame
tf_timeout: 0.2       # s
replan_start_snap: 1.0  # m: a replan whose start (the believed pose) drifted out of free space starts at the nearest free point within this (beyond the text; 0 = refuse)
blocker_known_tolerance: 0.3  # m: an obstacle reported from STM this close to a mapped obstacle or the border is that one seen again: not a blocker

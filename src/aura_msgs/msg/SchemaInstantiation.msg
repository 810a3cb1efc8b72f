# A motor schema instantiation (SI) with its perceptual schema binding (L2055, L2180-2190).
string id                             # unique name of the SI
string schema                         # move_ahead, move_to_goal, avoid_static_obstacle, stay_on_path, noise, ...
SchemaParameter[] parameters          # slot fillers; defaults come from the schema database
string perceptual_schema              # find_obstacle, find_landmark, find_path, ... ('' for none)
SchemaParameter[] perceptual_parameters# slot fillers of the perceptual schema
float64 certainty_threshold           # 0..1: the motor SI acts once its percept passes this (Fig. 51: 0.7)
geometry_msgs/Point goal              # m, map frame, for goal-directed schemas
geometry_msgs/Point path_start        # m, map frame, for stay-on-path
geometry_msgs/Point path_end          # m, map frame, for stay-on-path
float64 heading                       # rad, map frame, for move-ahead

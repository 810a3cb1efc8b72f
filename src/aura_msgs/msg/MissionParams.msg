# Mission parameters posted by the mission planner (F4, L1009, L1070).
Header header
float64 max_velocity                  # m/s
float64 max_acceleration              # m/s^2
float64 safety_margin                 # m
string search                         # a1 | a3
string[] impassable_terrain           # terrain types made IMPASSABLE (e.g. grass after rain)

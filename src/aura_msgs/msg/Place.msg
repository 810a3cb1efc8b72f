# A named goal of the map file (e.g. ee_door).
string name
geometry_msgs/Point position          # m, map frame

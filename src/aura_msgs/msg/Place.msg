# A named goal of the map file (e.g. ee_door).
string name                           # name of the place, unique in its map
geometry_msgs/Point position          # m, map frame

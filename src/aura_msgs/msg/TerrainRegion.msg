# A terrain region of the map file (Ch. IV §4.1): a polygon of one terrain type.
string name                           # the region's name, unique in its map
string type                           # terrain type (concrete, grass, gravel, ...)
geometry_msgs/Polygon polygon         # m, map frame, counter-clockwise

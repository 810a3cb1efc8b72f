Header header
PerceivedObstacle[] obstacles         # every obstacle currently believed in

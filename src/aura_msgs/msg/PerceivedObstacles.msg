Header header
PerceivedObstacle[] obstacles

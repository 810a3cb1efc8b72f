# One new contact between the robot and anything in the simulated world.
Header header                         # stamp: when the contact started; frame_id: map
string other                          # what was hit: a map obstacle, border, unmodeled or moving obstacle name
string other_kind                     # border | obstacle | unmodeled | moving
geometry_msgs/Point position          # m, map frame: contact point
geometry_msgs/Vector3 normal          # unit vector, map frame, from the obstacle toward the robot
float64 depth                         # m, penetration depth at first contact
float64 speed                         # m/s, robot speed at first contact

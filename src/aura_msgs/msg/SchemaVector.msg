# The output of one motor schema instantiation in one control cycle.
string id                             # SI id
string schema                         # schema type
geometry_msgs/Vector3 vector          # m/s, in header frame of the enclosing SchemaVectors (z = 0)
float64 certainty                     # 0..1 of its perceptual schema; 1 when it has none
bool active                           # false while waiting for its percept to pass the threshold

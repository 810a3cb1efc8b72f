# One named numeric parameter of a schema instantiation, in SI units (m, rad, s) unless its
# name ends with a unit suffix.
string name                           # e.g. gain, sphere_of_influence, safety_radius
float64 value                         # value in the unit its name implies (SI by default)

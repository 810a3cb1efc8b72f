# The encoder processor's report (F19; L2894): Cartesian position integrated by the DRV's Z-80,
# in the DRV's own quanta, plus the same in SI units.
Header header                         # frame_id: odom
int32 x_tenths_ft                     # x in 0.1 ft
int32 y_tenths_ft                     # y in 0.1 ft
int32 heading_tenths_deg              # heading in 0.1 deg, counter-clockwise positive
float64 x                             # m, odom frame (x_tenths_ft converted)
float64 y                             # m, odom frame
float64 heading                       # rad, odom frame
float64 drive_position                # m, cumulative drive axis travel
float64 steer_position                # rad, cumulative steering axis angle

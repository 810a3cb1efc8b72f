# A reflex command from a panic process straight to the vehicle interface (F25, L2896-2906).
# It overrides every executing or queued command until RELEASE.
Header header                         # frame_id: base_link
uint8 STOP = 0                        # panic-stop: stop now and hold
uint8 AVOID = 1                       # panic-avoid: turn to heading and run distance
uint8 RELEASE = 2                     # give control back to the normal command stream
uint8 action                          # STOP, AVOID or RELEASE
string source                         # name of the panic process
string reason                         # words a person can read
int32 sonar                           # index 0..23 of the triggering transducer; -1 if none
float64 range                         # m, the reading that triggered it
float64 avoid_heading                 # rad, base_link, for AVOID
float64 avoid_distance                # m, for AVOID

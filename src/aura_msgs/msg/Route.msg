# A global route from the navigator (L1994): its publication is the route-deposited flag.
Header header                         # frame_id: map
uint32 id                             # increases with every new route
Leg[] legs                            # the legs in driving order
float64 length                        # m
float64 cost                          # m (distance weighted by traversability)
string search                         # a1 or a3
bool improved                         # true when path improvement ran
bool wait_on_blockage                  # the only way to the goal, tried again after a leg on it was blocked: a leg
                                      # blocked on it waits for the way to clear (L3615) before it fails

# Motor schema manager status to the pilot (F15).
Header header
uint8 RUNNING = 0
uint8 GOAL_REACHED = 1                # the implicit stop-when of move-to-goal fired
uint8 STALLED = 2                     # speed below threshold: a potential-field minimum (L2059)
uint8 DEADLINE_MISSED = 3             # hard deadline exceeded (cycling)
uint8 BLOCKED = 4                     # a non-yielding stay-on-path stopped at an obstacle (L2200-2210)
uint8 IDLE = 5                        # no SI instantiated
uint8 status                          # one of the values above
string reason                         # words a person can read
string[] active_ids                   # SIs currently acting
string[] waiting_ids                  # SIs waiting for their percept to pass the threshold
float64 speed                         # m/s, magnitude of the last motor command

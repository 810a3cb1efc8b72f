# Status of one leg, from the pilot to the navigator and cartographer (F9, F11).
Header header
uint32 route_id                       # Route.id of the route the leg belongs to
uint32 leg_index                      # Leg.index within that route
uint8 STARTED = 0
uint8 COMPLETE = 1                    # the leg-complete event (L1998)
uint8 FAILED = 2                      # local reorientation failed: ask for a new global route
uint8 REPLANNING_LOCALLY = 3
uint8 status                          # one of the values above
string reason                         # words a person can read
PerceivedObstacle[] blocking_obstacles   # obstacles from STM that blocked the leg (map frame)

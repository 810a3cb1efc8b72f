# Navigator -> mission planner (F5, L1020): what became of the current route. Published on every
# change; "the reason for failure is reported as well" (L1020).
Header header
uint32 route_id                       # Route.id of the route this is about
uint8 IDLE = 0                        # no route
uint8 ROUTE_DEPOSITED = 1             # a route was published for the pilot (L1994)
uint8 REPLANNED = 2                   # the pilot failed a leg; a new global route replaces it (L1028, L2043)
uint8 COMPLETE = 3                    # the pilot completed the last leg
uint8 FAILED = 4                      # no route around the blockage, or too many replans
uint8 CANCELLED = 5                   # the route was withdrawn
uint8 state                           # one of the values above
string reason                         # words a person can read
uint32 replans                        # global replans since the mission's first route
uint32 legs_completed                 # legs completed in this mission

# The STM base level for one leg.
Header header                         # frame_id: map
uint32 route_id                       # route the leg belongs to
uint32 leg_index                      # leg these meadows were instantiated for
InstantiatedMeadow[] meadows          # every meadow instantiated for the leg

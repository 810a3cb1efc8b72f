# The find-landmark SIs of one leg, from the pilot (L3299): every one replaces the set before.
Header header                         # stamp: when they take effect
int32 route_id                        # Route.id of the leg's route (-1: none)
int32 leg_index                       # the leg they were chosen for (-1: none)
FindLandmark[] sis                    # empty: watch for nothing

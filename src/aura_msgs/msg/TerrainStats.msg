# Odometric error statistics of one terrain type: Table 3 of the dissertation (L3126-3151).
# Stored in the text's own units, exactly as measured (ft, deg); consumers convert.
string terrain                        # terrain type these numbers belong to (tile, concrete, gravel, grass, ...)
float64 mean_translational_error      # ft lost per ft commanded (the robot never goes further than commanded)
float64 mean_inertial_error           # ft lost per move, independent of distance
float64 translational_stddev          # ft per ft commanded
float64 mean_drift                    # deg of heading change per ft travelled
float64 drift_stddev                  # deg per ft travelled
float64 mean_rotational_error         # deg lost per deg commanded
float64 rotational_stddev             # deg per deg commanded
float64 skitter                       # ft of sideways translation per deg turned
float64 skitter_stddev                # ft per deg turned

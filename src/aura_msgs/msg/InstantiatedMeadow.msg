# A meadow of short-term memory's base level, instantiated for the current leg (L1968, L1998).
uint8 TAG_START = 0
uint8 TAG_END = 1
uint8 TAG_ON_PATH = 2
uint8 TAG_ADJACENT = 3
uint8 TAG_OTHER = 4
uint8 tag                             # one of TAG_*
int32 ltm_meadow                      # id of the parent meadow in long-term memory
bool active                           # false once its leg is complete (kept cached, L1998)
Meadow meadow                         # its geometry and data, m, map frame

"""Python side of AuRA's cartographer: tools load maps through the C++ loader (aura_map_tool)."""

# An edge of the region graph: regions `a` and `b` (indices into OfficeMap.regions) are connected
# and `distance_m` is the shortest collision-free path length between their means, metres.
uint32 a
uint32 b
float64 distance_m

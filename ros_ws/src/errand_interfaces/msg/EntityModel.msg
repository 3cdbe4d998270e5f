# What the robot knows a priori about a person or an object (thesis 7.2.2).
uint8 KIND_PERSON=1
uint8 KIND_OBJECT=2
string id
uint8 kind
# Label the depth camera reports in LaserScan.intensities for this entity (>= 1; 0 = wall).
uint16 label
# Radius of the entity's footprint, metres.
float64 radius_m
# Prior probability of each region, indexed like OfficeMap.regions (sums to 1).
float64[] region_prior
# Region transition matrix, row-major N x N over OfficeMap.regions: entry [i*N + j] is the
# probability of moving from region i to region j within one transition_period_s. Identity for
# objects (they move only when carried).
float64[] transition_matrix
float64 transition_period_s

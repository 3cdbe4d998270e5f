# The tracker's belief about one entity (thesis 7.4).
string entity_id
# P(entity in region i), indexed like OfficeMap.regions; sums to 1.
float64[] region_probabilities
string most_likely_region
uint32 most_likely_region_index
# A subsample of the particles: positions in the map frame (m), region index, normalised weight.
float32[] particle_x
float32[] particle_y
uint32[] particle_region
float32[] particle_weight
# Sim time the entity was last detected (zero if never).
builtin_interfaces/Time last_seen
# The robot holds it (an object it picked up): it is with the robot, not in a region; the region
# probabilities are those it had when picked up, and no observation moves them.
bool held
# It was handed over (an object delivered): it is with its person and is no longer searched for.
bool delivered

# Beliefs about every entity. header.stamp is the time the belief is about: the observation time
# for /beliefs, t - lag for /beliefs/smoothed. header.frame_id = map.
std_msgs/Header header
# 0 for filtered beliefs, k >= 1 for fixed-lag smoothed beliefs k updates back.
uint32 lag
# Stamp of the newest observation incorporated.
builtin_interfaces/Time observation_stamp
Belief[] beliefs

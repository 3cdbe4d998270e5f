# Ground truth of every entity, map frame.
std_msgs/Header header
EntityState[] entities

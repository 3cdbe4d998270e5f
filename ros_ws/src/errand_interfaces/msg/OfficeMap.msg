# The office: geometry, regions, the region graph and the prior models of people and objects.
# Published once, transient local. All coordinates in `header.frame_id` (map), metres.
std_msgs/Header header
string name
WallSegment[] walls
Room[] rooms
Door[] doors
Region[] regions
RegionEdge[] region_graph
EntityModel[] entities
# The depth camera's range, m: what the policy's visibility features assume (the simulator's).
float64 camera_range_m

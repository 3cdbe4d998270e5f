# A room: a simple polygon in the map frame, vertices in order, metres (z unused).
string name
geometry_msgs/Point[] polygon

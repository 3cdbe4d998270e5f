# Ground-truth state of one person or object (simulator only; the tracker and policy never read it).
string id
uint8 kind
# Position and heading in the map frame, metres and radians.
geometry_msgs/Pose2D pose
# The region the entity is in (its Markov state; while a person walks to a new region, that region).
string region
# True while the robot carries the object.
bool held
# True once the object has been delivered.
bool delivered

# One detection by a person or object detector (what a real robot publishes instead of a labelled
# depth scan), in the camera frame named by its LabelledDetectionArray's header.
# The entity it names, an id of the office file (a detector that re-identifies people and objects).
string label
# The detector's confidence, 0..1 (detections below the observation node's min_score are dropped).
float32 score
# Where, in the camera frame (REP-103: x forward, y left): a position when has_position, else a
# range and bearing (bearing counter-clockwise from the camera's x axis), m and rad.
bool has_position
geometry_msgs/Point position
float64 range_m
float64 bearing_rad

# What the robot saw at one depth scan (thesis 7.3). header.stamp = the scan time (sim time),
# header.frame_id = map.
std_msgs/Header header
# Robot base pose and the depth sensor pose in the map frame, metres and radians.
geometry_msgs/Pose2D robot_pose
geometry_msgs/Pose2D sensor_pose
# The unoccluded field of view: from the sensor, beam i at bearing sensor_pose.theta + angle_min +
# i * angle_increment sees free space out to visible_ranges[i] metres (clipped by walls, people and
# range_max_m). As a polygon, map frame, closed implicitly: field_of_view.
float32 angle_min
float32 angle_increment
float32 range_max_m
float32[] visible_ranges
geometry_msgs/Point32[] field_of_view
# Detections of entities (possibly false positives).
Detection[] detections
# Observation model parameters the detections were made with, so the tracker's likelihoods match:
# standard deviations along and across the ray (m), miss probability, false positives per scan.
float64 sigma_along_m
float64 sigma_across_m
float64 miss_probability
float64 false_positive_rate

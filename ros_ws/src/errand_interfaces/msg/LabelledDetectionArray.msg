# Every detection of one camera frame. header.stamp: when the image was taken; header.frame_id:
# the camera frame, whose pose in the map frame comes from /tf and /tf_static. An array with no
# detections is information too: nothing the detector knows was in the camera's view.
std_msgs/Header header
LabelledDetection[] detections

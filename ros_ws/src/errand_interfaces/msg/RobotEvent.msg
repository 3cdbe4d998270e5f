# Something that happened to the robot, for a command or on its own.
uint8 DONE=0
uint8 FAILED=1
uint8 TIMED_OUT=2
uint8 PICKED_UP=3
uint8 DELIVERED=4
uint8 STARTED=5
# A PUT_DOWN's end: `object_id` lies in `region` (the robot no longer holds it).
uint8 PLACED=6
# A handed-over `object_id` is back in the office: `person_id` left it where such objects are
# kept (a simulator option); where exactly is for the robot to find. Of no command (id 0).
uint8 RETURNED=7
std_msgs/Header header
uint32 command_id
uint8 command_type
uint8 type
string region
string object_id
string person_id
uint32 task_id
# Why, for FAILED and TIMED_OUT; empty otherwise.
string reason
# Sim seconds from the command's start to this event.
float64 elapsed_s
# The objects the robot holds after this event (the robot is their one owner).
string[] held
# FAILED at once because the robot could not even try the command (unknown names, hands full,
# already held or delivered, not holding): repeating it unchanged is refused again.
bool refused

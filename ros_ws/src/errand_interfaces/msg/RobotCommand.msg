# A task-level command for the robot (thesis 7.5).
#   MOVE_TO: move towards `region` for at most `duration_s` seconds (sim time).
#   PICK_UP: pick up `object_id`, believed to be in `region`.
#   DELIVER: hand the held `object_id` to `person_id`, believed to be in `region`.
#   PUT_DOWN: put the held `object_id` down in `region` (empty: where the robot stands).
#   STOP:    abandon the current command and stand still.
uint8 STOP=0
uint8 MOVE_TO=1
uint8 PICK_UP=2
uint8 DELIVER=3
uint8 PUT_DOWN=4
std_msgs/Header header
# Chosen by the sender, echoed in every RobotEvent about this command.
uint32 command_id
uint8 type
string region
float64 duration_s
string object_id
string person_id
# The task this command serves (0 = none).
uint32 task_id

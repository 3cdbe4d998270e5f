# What the robot holds and does, from the simulator (the one owner of "held"): latched, published
# at start and on every change, so that a node that (re)starts learns it at once.
std_msgs/Header header
# The objects in the robot's hands.
string[] held
# The command running (0 = none) and its RobotCommand type.
uint32 running_id
uint8 running_type
# The largest command id the robot has been sent (a restarted policy numbers on from here).
uint32 last_command_id
# Every hand-over so far, oldest first.
Handover[] handovers
# How many objects the robot can hold at once.
uint8 carry_capacity
# Its latest refusals (at most 16), oldest first: a queue that was down learns of them.
Refusal[] refusals

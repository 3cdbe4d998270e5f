# A command the robot refused (it could not even try it), for its task, and why.
uint32 command_id
uint32 task_id
string object_id
string reason
builtin_interfaces/Time stamp

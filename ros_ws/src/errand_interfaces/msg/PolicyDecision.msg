# One decision of the policy (thesis 6.2, 7.5).
std_msgs/Header header
ActionValue[] candidates
uint32 chosen_index
RobotCommand chosen
bool explore
# Reward received since the previous decision, and the TD error of the update it triggered.
float64 reward
float64 td_error
# Sim seconds since the previous decision.
float64 elapsed_s
# The policy's feature names (a learned policy's; empty for the manual one): each candidate's
# contributions are given in this order.
string[] feature_names
# What the decision was made on, for its replay: the stamps of the /beliefs, /odom and /tasks
# messages it read, the ids of the open tasks it considered (a task whose object the robot has
# just handed over is left out before /tasks says so) and the objects the robot held.
builtin_interfaces/Time beliefs_stamp
builtin_interfaces/Time odom_stamp
builtin_interfaces/Time tasks_stamp
uint32[] task_ids
string[] held

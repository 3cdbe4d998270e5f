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

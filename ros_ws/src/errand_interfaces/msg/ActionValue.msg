# A candidate action and its value Q(s, a).
RobotCommand action
float64 q
# A linear Q's terms w_i * phi_i(s, a), in the order of PolicyDecision.feature_names (they sum
# to q); empty for a policy that is not linear in features.
float64[] contributions

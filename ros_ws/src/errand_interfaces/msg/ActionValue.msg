# A candidate action and its value Q(s, a).
RobotCommand action
float64 q

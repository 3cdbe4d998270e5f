"""errand_ros: the ROS layer of errand, thin rclpy nodes over the core (errand, office_sim).

nodes/ (one node per file), params/ (their parameters and configs), convert/ (messages <->
core types, by family), rerun_bridge/ (Rerun logging), health/ (/diagnostics and the doctor),
command_line/ (``./errand``); graph.py (the topic table), runtime.py and entry.py (the process).
"""

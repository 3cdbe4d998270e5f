"""``./errand``: the command (errand_command) and its ROS verbs (bag_cli, task_cli); ``doctor``
is health's and ``train`` errand_lab's.
"""

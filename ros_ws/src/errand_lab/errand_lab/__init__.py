"""errand_lab: headless experiments, above errand and office_sim and below the benchmarks and
the command line; imports no rclpy.

- :mod:`errand_lab.episode`: ``make_episode`` / ``run_episode`` / ``make_policy`` (one episode,
  the same way everywhere);
- :mod:`errand_lab.fanout`: where episodes are fanned out (local worker processes, or Ray);
- :mod:`errand_lab.train_policy`: the Smoothed Sarsa trainer (``./errand train policy``);
- :mod:`errand_lab.train_rewards`, :mod:`errand_lab.reward_task`: the BIRL / BRS trainers'
  front and the robot's delivery task (``./errand train birl|brs``);
- :mod:`errand_lab.cli`: the ``train`` verbs.
"""

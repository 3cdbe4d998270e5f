"""errand_lab: headless experiments, above errand and office_sim and below the benchmarks and
the command line; imports no rclpy.

- :mod:`errand_lab.episode`: ``make_episode`` / ``run_spec`` / ``run_episode`` (one episode, the
  same way everywhere; a policy is built by ``errand.policy.spec.make_policy``);
- :mod:`errand_lab.oracle`: the ground-truth reference, registered as policy kinds;
- :mod:`errand_lab.fanout`: where episodes are fanned out (local worker processes, or Ray);
- :mod:`errand_lab.train_policy`: the Smoothed Sarsa trainer (``./errand train policy``);
- :mod:`errand_lab.train_rewards`, :mod:`errand_lab.reward_task`: the BIRL / BRS trainers'
  front and the robot's delivery task (``./errand train birl|brs``);
- :mod:`errand_lab.episode_cli`: ``./errand episode``;
- :mod:`errand_lab.stats`: means and intervals over seeds;
- :mod:`errand_lab.bench`: the benchmarks' library (bench/*.py are scripts over it);
- :mod:`errand_lab.report`: docs/results.md, generated from bench/results/*.json;
- :mod:`errand_lab.cli`: the ``train`` and ``episode`` verbs.
"""

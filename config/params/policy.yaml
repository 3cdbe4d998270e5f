# Parameters of policy_node (errand_ros/params/policy_params.py lists each with its range).
policy:
  ros__parameters:
    use_sim_time: true
    policy: sarsa
    weights: config/policy/learned.yaml  # relative to the working directory; run.sh passes its own
    learning: false
    smoothing: k  # the learning policy's delayed backup: k (Algorithm 3) or mu (Algorithm 4)
    k: 2
    mu: 0.9
    believe: 0.5
    move_s: 60.0
    cost_per_s: 1.0
    shaped_reward:
      picked_up: 0.0
      delivered: 0.0
      failed: 0.0
      timed_out: 0.0
      file: ''  # a trained reward over the task's abstract states (config/rewards/*.yaml)
      scale: 1.0
    decide_period_s: 0.5

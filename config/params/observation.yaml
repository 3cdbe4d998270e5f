# Parameters of observation_node (errand_ros/params/observation_params.py lists each with its range).
observation:
  ros__parameters:
    use_sim_time: true
    sigma_along_m: 0.15
    sigma_across_m: 0.08
    miss_probability: 0.1
    false_positive_rate: 0.02
    seed: 0

# Parameters of tracker_node (errand_ros/params/tracker_params.py lists each with its range).
tracker:
  ros__parameters:
    use_sim_time: true
    filter_type: region
    particles_per_entity: 1000
    lag: 5
    lag_s: 120.0
    update_period_s: 0.5
    resample_threshold: 0.5
    relaxation_s: 5.0
    particle_subsample: 100
    markers_period_s: 1.0
    seed: 0
    resubscribe_after_s: 3.0

# Parameters of sim_node (errand_ros/params/sim_params.py lists each with its range).
sim:
  ros__parameters:
    use_sim_time: true
    office: default
    physics_dt: 0.01
    substeps: 2
    real_time_factor: 1.0
    laser_rate_hz: 10.0
    depth_rate_hz: 2.0
    odom_rate_hz: 20.0
    ground_truth_rate_hz: 2.0
    laser_beams: 360
    laser_range_max_m: 10.0
    laser_noise_std_m: 0.01
    depth_beams: 64
    depth_fov_rad: 1.0471975511965976
    depth_range_max_m: 4.0
    depth_noise_std_m: 0.02
    camera_offset_m: 0.1
    max_speed_mps: 0.8
    reach_m: 1.0
    manipulation_time_s: 1.0
    return_after_s: 0.0
    carry_capacity: 1

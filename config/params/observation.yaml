# Parameters of observation_node (errand_ros/params/observation_params.py lists each with its range).
observation:
  ros__parameters:
    use_sim_time: true
    sigma_along_m: 0.15
    sigma_across_m: 0.08
    miss_probability: 0.1
    false_positive_rate: 0.02
    # What the robot senses entities with: depth_scan (the simulator's labelled /depth/scan) or
    # detections (a detector's /detections; docs/robot.md). run.sh --input sets it.
    input: depth_scan
    # The camera's view, for input detections (a labelled depth scan carries its own).
    camera_fov_rad: 1.0471975511965976
    camera_range_max_m: 4.0
    camera_beams: 64
    min_score: 0.5
    seed: 0

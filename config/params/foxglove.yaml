# Parameters of foxglove_node (errand_ros/params/foxglove_params.py lists each with its range).
foxglove:
  ros__parameters:
    use_sim_time: true
    host: 127.0.0.1
    port: 8765
    message_backlog_size: 1024

# Parameters of rerun_node (errand_ros/params/rerun_params.py lists each with its range).
rerun:
  ros__parameters:
    use_sim_time: true
    mode: save
    file: errand.rrd
    url: rerun+http://127.0.0.1:9876/proxy

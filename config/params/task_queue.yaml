# Parameters of task_queue_node (errand_ros/params/task_queue_params.py lists each with its range).
# run.sh sets journal (the run directory's tasks.jsonl) and scenario (the run's scenario).
task_queue:
  ros__parameters:
    use_sim_time: true
    journal: ""
    scenario: ""
    publish_period_s: 1.0

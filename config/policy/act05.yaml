features:
- bias
- move
- pick_up
- deliver
- p_entity
- p_entity_act
- distance
- p_over_distance
- priority
- priority_p_over_distance
- holding
- info_entity
- info_tasks
- others_waiting
weights:
- -60.30841876263499
- -23.682107541339818
- -26.656023708959353
- -9.970287512335705
- -2.919544080376113
- 5.320638605288245
- -2.780004756187947
- 1.865596212395012
- -2.701137612399142
- 9.980311195367543
- -3.341272926249645
- 1.2904561660015754
- 36.399028342495725
- -69.18242261062099
trained:
  episodes: 1200
  wall_s: 2035.8
  final_eval_total_s: 161.47500000000002
  manual_eval_total_s: 161.32777777777778
  k: 2
  alpha: 0.05
  gamma: 0.995
  state_mode: most_likely
  particles: 300
  lag_updates: 240
  time_limit_s: 1800.0
  seed: 0
  workers: 2
  epsilon: 0.3
  epsilon_min: 0.02
  epsilon_episodes: 500
  eval_every: 100
  eval_seeds: 6
  offices:
  - default
  - twin_corridor
  - generated
  sizes:
  - 1
  - 2
  - 3
  - 4
  - 5
  - 6
  - 7
  - 8
  - 9
  - 10
  act_min: 0.5
  note: 'the shipped weights (learned.yaml) with act_min 0.5: a pick-up or delivery
    only where the filtered P >= 0.5 or where the robot stands'

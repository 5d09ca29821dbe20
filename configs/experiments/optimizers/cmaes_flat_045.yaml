# What walking at 0.45 m/s costs at best on flat ground under the coupled 1 ms physics: CMA-ES
# (sigma0 0.05: at 0.15 most of the first generations fell) from the flat record
# (configs/gaits/cmaes_flat_coupled_many.yaml, 0.667 m/s; its 14 free genes, the period T and the
# step amplitudes among them, and its noise) minimises the weighted sum cost_of_transport +
# 10 speed_gap + 2 fall_share (docs/study.md, "Walking objectives"): a weight on |speed - 0.45|
# above the slope of the cost over speed pins the speed, and a fall in one of the 2 runs of 15 s
# costs 1, more than any cheaper gait gains. 1,500 evaluations took 30 min on one thread.
# Measured (docs/results/optimizers.md, "The cost of 0.45 m/s"): the rescore pick walks
# 0.45 m/s at a cost of transport of 1.56 (81 J/m; the fastest NSGA-II member pays 1.30,
# 67.9 J/m at 0.682 m/s), falling early in 2 of 40 unseen runs.
# Run: bin/study run configs/experiments/optimizers/cmaes_flat_045.yaml --threads 1
# then bin/study rescore results/cmaes_flat_045 --top 20 --runs 10 --threads 1
#      bin/study front-rescore results/cmaes_flat_045 --runs 10 --threads 1
#        --gait results/cmaes_flat_045/best_rescored.yaml --gait results/cmaes_flat_045/best.yaml
#        --gait configs/gaits/cmaes_flat_coupled_many.yaml
#        --gait results/reference/optimizers/nsga2_flat_speed_energy/best.yaml
#      bin/study replay results/cmaes_flat_045/best_rescored.yaml --runs 10 --seed 777 --json
study: cmaes_flat_045
seed: 45
threads: 1                # results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 2
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: 0.0, upper: 0.5}
  objectives: [cost_of_transport, speed_gap, fall_share]
  objective_weights: [1, 10, 2]
  target_speed: 0.45
  reference_point: [5, 0.5, 1]    # cost of transport 5, 0.5 m/s off the target, every run falls
optimizer:
  name: cmaes
  start: configs/gaits/cmaes_flat_coupled_many.yaml
  params: {sigma0: 0.05}
budget:
  max_evaluations: 1500

# Walking as a two-objective problem: NSGA-II trades speed (max) against the cost of transport
# (min; the servos' mechanical power over weight times speed, docs/study.md, "Walking
# objectives") on flat ground under the coupled 1 ms physics, around the flat record
# (configs/gaits/cmaes_flat_coupled_many.yaml: its 14 free genes and noise, the record itself in
# the first population, the rest uniform in the bounds). 2 runs of 15 s per point; 360
# evaluations took 19 min on 1-2 threads of a loaded machine.
# Measured (docs/results/optimizers.md): the front is the fast corner, 0.677-0.686 m/s at a cost
# of transport of 1.23-1.30; every slower gait found costs more per metre. Rescored on 10
# unseen runs, 4 of its 5 members stay non-dominated; the record (0.667 m/s, 1.34) is dominated;
# Table 4 falls in every run.
# Run: bin/study run configs/experiments/optimizers/nsga2_flat_speed_energy.yaml
# then bin/study front-rescore results/nsga2_flat_speed_energy --runs 10
#        --gait configs/gaits/cmaes_flat_coupled_many.yaml --gait configs/gaits/paper_table4_flat.yaml
#        --gait-own configs/gaits/paper_table4_flat.yaml
#      bin/study plot results/nsga2_flat_speed_energy
#      bin/study view results/nsga2_flat_speed_energy --front 245,274
study: nsga2_flat_speed_energy
seed: 1
threads: 2                # results do not depend on it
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
  objectives: [speed, cost_of_transport]
  reference_point: [0, 5]    # speed 0 m/s, cost of transport 5
optimizer:
  name: 'pagmo:nsga2'
  start: configs/gaits/cmaes_flat_coupled_many.yaml
  params: {population: 24}
budget:
  max_evaluations: 360

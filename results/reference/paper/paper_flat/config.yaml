study: paper_flat
seed: 100
threads: 2
output: results/paper_flat
checkpoint_every: 1
problem:
  type: walking
  runs: 3
  env:
    engine: bullet
    profile: vrep_nao
    servo_solve: coupled
    integrator:
      step: 0.001
  terrain:
    type: flat
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.005
    friction_rel_stddev: 0.05
optimizer:
  name: ga
  params:
    blx_alpha: 0.5
    bound_handling: "none"
    convergence_threshold: 0
    crossover_probability: 0.90000000000000002
    mutation_probability: 0.050000000000000003
    mutation_stddev: 1
    population: 150
    replacement: 0.80000000000000004
    scaling_multiplier: 1.2
    selection: "roulette"
budget:
  max_evaluations: 0
  max_generations: 21
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10

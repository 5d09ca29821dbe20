# The walking bench of configs/bench/walking_pagmo.yaml carried to 1,000 evaluations for the
# paper's GA, walkopt's CMA-ES and the three leaders at 300 (grey wolf, generational PSO, CRS2):
# 5 optimizers x 8 seeds, the same problem and seeds.
#   bin/study bench configs/bench/walking_pagmo_1000.yaml --threads 2
# docs/benchmarks.md, "pagmo2's algorithms on walking", has the table.
bench: walking_pagmo_1000
seeds: 8
budget:
  max_evaluations: 1000
optimizers:
  - label: ga_paper
    name: ga
    params: {population: 150, replacement: 0.8, bound_handling: none}
  - name: cmaes
    params: {restarts: bipop}
  - name: nlopt:GN_CRS2_LM
  - name: pagmo:pso_gen
  - name: pagmo:gwo
problems:
  - label: walking_flat
    type: walking
    env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
    runs: 1
    terrain: {type: flat}
    episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
    noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
    # 150 = a 15 s episode without a fall that gets ~4.5 m ahead (1 + 15 + 10 D + 20 dx); the
    # paper's best (8.1 m) scores ~260.
    target: 150

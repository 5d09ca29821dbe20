# pagmo2's algorithms beside the project's optimizers on the flat walking problem of
# configs/bench/walking_quick.yaml (one noisy 15 s episode per evaluation, the diagonal 2 ms
# physics): 11 optimizers x 8 seeds x 300 evaluations.
#   bin/study bench configs/bench/walking_pagmo.yaml --threads 2
# docs/benchmarks.md, "pagmo2's algorithms on walking", has the table. As on the test functions,
# pagmo's own convergence tests are off so every run spends the whole budget.
bench: walking_pagmo
seeds: 8
budget:
  max_evaluations: 300
optimizers:
  - label: ga_paper
    name: ga
    params: {population: 150, replacement: 0.8, bound_handling: none}
  - name: cmaes
    params: {restarts: bipop}
  - name: random
  - name: nlopt:GN_CRS2_LM
  - name: pagmo:sade
    params: {ftol: 0, xtol: 0}
  - name: pagmo:de1220
    params: {ftol: 0, xtol: 0}
  - name: pagmo:pso_gen
  - name: pagmo:gwo
  - name: pagmo:bee_colony
  - name: pagmo:cmaes
    params: {ftol: 0, xtol: 0}
  - name: pagmo:xnes
    params: {ftol: 0, xtol: 0}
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

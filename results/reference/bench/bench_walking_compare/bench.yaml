bench: walking_compare
seeds: 3
budget:
  max_evaluations: 1000
optimizers:
  - label: ga_paper
    name: ga
    params:
      population: 150
      replacement: 0.8
      crossover_probability: 0.9
      blx_alpha: 0.5
      bound_handling: none
      mutation_probability: 0.05
      mutation_stddev: 1.0
      selection: roulette
      scaling_multiplier: 1.2
  - name: cmaes
    params: {restarts: bipop}
  - name: random
  - name: nlopt:LN_BOBYQA
    params: {initial_x: random}
  - name: nlopt:GN_CRS2_LM
  - name: ceres:lsq
    params: {initial_x: random}
  - name: ceres:lbfgs
    params: {step: 0.02, initial_x: random}
problems:
  - label: walking_flat
    type: walking
    env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
    runs: 3
    terrain: {type: flat}
    episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
    noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
    target: 260

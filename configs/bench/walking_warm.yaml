# The target "paper's fitness (260) in under 300 evaluations", from a published start instead of
# a cold one: every optimizer starts from the paper's own Table 4 individual (clamped into the
# bounds: its knee C = 3.29 lies outside them), which falls after 1.1 s here (score 9.5).
# The 13-gene flat problem of configs/bench/walking_free.yaml, 300 evaluations, 3 seeds.
#   bin/study bench configs/bench/walking_warm.yaml
bench: walking_warm
seeds: 3
budget:
  max_evaluations: 300
optimizers:
  - label: ga_paper         # the start is its initial population's first member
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
  - name: cmaes               # sigma 0.3 of each gene's range
  - label: cmaes_sigma0.1
    name: cmaes
    params: {sigma0: 0.1}
  - name: nlopt:LN_BOBYQA
  - name: nlopt:LN_SBPLX
  - name: nlopt:GN_CRS2_LM
  - label: ceres_lbfgs
    name: ceres:lbfgs
    params: {step: 0.02}
problems:
  - label: walking_flat_free_from_table4
    type: walking
    env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
    runs: 3
    terrain: {type: flat}
    episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
    noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
    genome:
      - {name: Cb, lower: 0.0, upper: 1.0}
      - {name: Eb, lower: 0.0, upper: 0.5}
      - {name: th, lower: 0.0, upper: 0.5}
    start: configs/gaits/paper_table4_flat.yaml
    target: 260

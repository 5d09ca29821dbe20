# The optimizer comparison on the paper's flat walking problem
# (configs/experiments/paper/paper_flat_simbody.yaml's problem: fitness = mean equation-5 score of 3
# noisy 15 s episodes): the paper's GA, CMA-ES, random search, the two NLopt algorithms that did
# best on the test functions, and both Ceres optimizers, each with the same 1,000 evaluations, 3
# seeds.
#   bin/study bench configs/bench/walking_compare.yaml --threads 1
# Measured: see docs/benchmarks.md (about 1.5 h on one core). The paper GA's own budget (2,550
# evaluations) is configs/bench/walking.yaml (hours).
bench: walking_compare
seeds: 3
budget:
  max_evaluations: 1000
optimizers:
  - label: ga_paper
    name: ga
    params:                 # the paper flat study's GA without its generation cap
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
  - name: ceres:lsq           # residuals 400 - score per episode, finite differences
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
    # The paper's best flat individual: 8.1 m in 15 s on all 3 runs scores about 260.
    target: 260

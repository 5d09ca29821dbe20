# The optimizer comparison on the 13-gene flat problem of
# configs/experiments/flat/cmaes_flat_free.yaml (the paper's problem with its fixed genes Cb, Eb, th
# freed), where the paper's fitness of 260 is within reach (cmaes_flat_free found 317.7 from a warm
# start). Cold starts, as in configs/bench/walking_compare.yaml: the GA, CMA-ES and CRS2 (the best
# three there), 600 evaluations, 2 seeds; "evaluations to 260" is the target "paper's fitness in <
# 300 evaluations".
#   bin/study bench configs/bench/walking_free.yaml
bench: walking_free
seeds: 2
budget:
  max_evaluations: 600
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
  - name: nlopt:GN_CRS2_LM
problems:
  - label: walking_flat_free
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
    target: 260

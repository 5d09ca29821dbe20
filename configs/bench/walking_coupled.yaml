# The optimizer comparison (configs/bench/walking_compare.yaml) on the paper's flat problem under
# the servo fidelity fix (env.servo_solve: coupled, 1 ms steps): the paper's GA, CMA-ES, random
# search and the best NLopt algorithm there (CRS2), 300 evaluations each (the budget of the target
# for reaching the paper's 260), 3 seeds. The gradient methods (BOBYQA, L-BFGS, Ceres) are left out:
# on the default physics they stalled on the noisy, piecewise-constant score (docs/benchmarks.md).
#   bin/study bench configs/bench/walking_coupled.yaml
bench: walking_coupled
seeds: 3
budget:
  max_evaluations: 300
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
  - name: nlopt:GN_CRS2_LM
problems:
  - label: walking_flat_coupled
    type: walking
    runs: 3
    terrain: {type: flat}
    env: {servo_solve: coupled, integrator: {step: 0.001}}
    episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
    noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
    target: 260

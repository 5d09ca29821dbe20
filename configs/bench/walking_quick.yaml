# A quick optimizer comparison on the flat walking problem: every optimizer gets the same
# 1,000 evaluations of one 15 s episode each, 2 seeds; about 15 minutes on 2 cores.
#   bin/study bench configs/bench/walking_quick.yaml
# The full comparison at the paper's budget is configs/bench/walking.yaml (hours).
bench: walking_quick
seeds: 2
budget:
  max_evaluations: 1000
optimizers:
  - label: ga_paper
    name: ga
    params: {population: 150, replacement: 0.8, bound_handling: none}
  - name: cmaes
    params: {restarts: bipop}
  - name: random
  - name: nlopt:LN_BOBYQA
    params: {initial_x: random}
  - name: nlopt:GN_CRS2_LM
  - name: ceres:lbfgs
    params: {step: 0.02, initial_x: random}   # finite differences on a noisy objective
problems:
  - label: walking_flat
    type: walking
    env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
    runs: 1
    terrain: {type: flat}
    episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
    noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
    # 150 = a 15 s episode without a fall that gets ~4.5 m ahead (1 + 15 + 10 D + 20 dx); the
    # paper's best (8.1 m) scores ~260. The full comparison is configs/bench/walking_compare.yaml.
    target: 150

# Trust-region Bayesian optimization (optimizer `turbo`, TuRBO-1) against the best optimizer so far
# on the 300-evaluation budget: the paper's flat problem under the default physics (the coupled
# servo solve, 1 ms; configs/experiments/paper/paper_flat_simbody.yaml's problem), 300 evaluations,
# 3 seeds, target 260. Same problem, seeds and budget as configs/bench/walking_coupled.yaml, so
# CRS2's rows repeat its numbers and the GA, CMA-ES and random rows there compare directly.
#   bin/study bench configs/bench/walking_turbo.yaml
bench: walking_turbo
seeds: 3
budget:
  max_evaluations: 300
optimizers:
  - name: turbo             # batches of 4, 20-point design, GP on the start's points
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

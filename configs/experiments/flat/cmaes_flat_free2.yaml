# Beyond the paper: stage 2 of configs/experiments/flat/cmaes_flat_free.yaml (13 free genes): CMA-ES restarted at
# stage 1's rescore pick (evaluation 1961: 282.7 on 10 unseen runs, 0.642 m/s, 2 falls) with a
# smaller step, 1,500 more evaluations, to trade some of its speed for robustness.
# Run: bin/study run configs/experiments/flat/cmaes_flat_free2.yaml
study: cmaes_flat_free2
seed: 100                 # the authors' GAlib seed
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3                 # each individual walks 3 times; fitness = mean equation-5 score
  terrain: {type: flat}
  episode:
    control_tick: 0.025   # 25 ms: the paper halved V-REP's default 50 ms
    time_limit: 15.0      # 600 ticks
    fall_drop: 0.15       # fall: torso 0.15 m below its highest height so far
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:                 # fixed at 0 in the paper
    - {name: Cb, lower: 0.0, upper: 1.0}    # knee amplitude, second half-cycle
    - {name: Eb, lower: 0.0, upper: 0.5}    # hip roll amplitude, second half-cycle
    - {name: th, lower: 0.0, upper: 0.5}    # hip pitch phase (cycles)
optimizer:
  name: cmaes
  start: results/reference/flat/cmaes_flat_free/best_rescored.yaml   # the rescore pick of stage 1
  params: {sigma0: 0.05}  # a narrower local search (0.3 = the default, global)
budget:
  max_evaluations: 1500
# After the run: re-walk the 10 best evaluations 10 times on unseen seeds (study rescore).
rescore: {top: 10, runs: 10}

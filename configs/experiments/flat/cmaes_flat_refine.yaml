# Beyond the paper: CMA-ES refining the CMA-ES flat best (results/reference/flat/cmaes_flat, 248.8,
# found in 2,550 evaluations) with another 1,000 evaluations of the same flat problem, to
# push past the paper's 0.54 m/s. Total budget: 3,550 evaluations.
# Run: bin/study run configs/experiments/flat/cmaes_flat_refine.yaml
study: cmaes_flat_refine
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
optimizer:
  name: cmaes
  start: results/reference/flat/cmaes_flat   # its best.yaml: the initial mean
  params: {sigma0: 0.05}   # a local search around it (0.3 = the default, global)
budget:
  max_evaluations: 1000
# After the run: re-walk the 10 best evaluations 10 times on unseen seeds (study rescore).
rescore: {top: 10, runs: 10}

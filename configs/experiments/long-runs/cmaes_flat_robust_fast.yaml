# Beyond the paper: configs/experiments/long-runs/cmaes_flat_robust.yaml's recipe from the fastest flat gait
# (results/reference/flat/cmaes_flat_free2's rescore pick, 0.656 m/s, which falls under the dc servo
# line): random pushes on the torso (1.0 N std per 25 ms tick), 5 runs of 30 s, CMA-ES sigma 0.05.
# Run: bin/study run configs/experiments/long-runs/cmaes_flat_robust_fast.yaml
study: cmaes_flat_robust_fast
seed: 100
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 5                 # fitness = mean equation-5 score of 5 runs
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 30.0      # twice the paper's 15 s: late falls count
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05,
          push_stddev: 1.0}   # N per tick on the torso
  genome:                 # fixed at 0 in the paper
    - {name: Cb, lower: 0.0, upper: 1.0}    # knee amplitude, second half-cycle
    - {name: Eb, lower: 0.0, upper: 0.5}    # hip roll amplitude, second half-cycle
    - {name: th, lower: 0.0, upper: 0.5}    # hip pitch phase (cycles)
    - {name: Ky, lower: 0.0, upper: 0.5}    # the heading loop's gain
optimizer:
  name: cmaes
  start: results/reference/flat/cmaes_flat_free2/best_rescored.yaml   # the fastest flat gait's pick
  params: {sigma0: 0.05}
budget:
  max_evaluations: 1000
rescore: {top: 10, runs: 10}

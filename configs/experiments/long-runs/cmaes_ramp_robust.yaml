# Beyond the paper: the flat robustness recipe (configs/experiments/long-runs/cmaes_flat_robust.yaml) on the ramp.
# CMA-ES from the fastest ramp gait's rescore pick (results/reference/ramp/cmaes_ramp_free3, 0.517-
# 0.528 m/s over 20 unseen runs, 3 falling at the start) under random horizontal pushes on the
# torso (1.0 N std per 25 ms tick: 5/10 of the start gait's 30 s runs fall), 5 runs of 30 s.
# The pick is then judged under the paper's noise (docs/results/).
# Run: bin/study run configs/experiments/long-runs/cmaes_ramp_robust.yaml
study: cmaes_ramp_robust
seed: 100
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 5                 # fitness = mean equation-5 score of 5 runs
  terrain: {type: ramp, ramp_angle_deg: 5.0}   # ramp runs also stop on sideways drift or sliding back
  episode:
    control_tick: 0.025
    time_limit: 30.0      # twice the paper's 15 s: late falls count
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05,
          push_stddev: 1.0}   # N per tick on the torso
  genome:
    - {name: Ky, lower: -3.0, upper: 3.0}   # the heading loop
    - {name: Cb, lower: 0.0, upper: 1.0}    # knee amplitude, second half-cycle (paper: 0)
    - {name: Eb, lower: 0.0, upper: 0.5}    # hip roll amplitude, second half-cycle (paper: 0)
    - {name: th, lower: 0.0, upper: 0.5}    # hip pitch phase, cycles (paper: 0)
optimizer:
  name: cmaes
  start: results/reference/ramp/cmaes_ramp_free3/best_rescored.yaml
  params: {sigma0: 0.05}
budget:
  max_evaluations: 1000
rescore: {top: 10, runs: 10}

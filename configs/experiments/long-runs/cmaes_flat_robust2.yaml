# Beyond the paper: stage 2 of configs/experiments/long-runs/cmaes_flat_robust.yaml, from its rescore pick (10/10 long
# runs to 200 m on 3 of 5 seed sets, 50/50 when settled in its gait's pose), with every run
# settled in the gait's neutral pose (episode.start_pose: gait), same pushes, 1,000 evaluations:
# does it buy speed while keeping the long runs?
# Run: bin/study run configs/experiments/long-runs/cmaes_flat_robust2.yaml
study: cmaes_flat_robust2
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
    start_pose: gait      # settle in the gait's neutral pose (beyond the paper)
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05,
          push_stddev: 1.5}   # N per tick on the torso; 2 N makes 7/10 of the start gait's 60 s runs fall
  genome:                 # fixed at 0 in the paper
    - {name: Cb, lower: 0.0, upper: 1.0}    # knee amplitude, second half-cycle
    - {name: Eb, lower: 0.0, upper: 0.5}    # hip roll amplitude, second half-cycle
    - {name: th, lower: 0.0, upper: 0.5}    # hip pitch phase (cycles)
    - {name: Ky, lower: 0.0, upper: 0.5}    # the heading loop's gain
optimizer:
  name: cmaes
  start: results/reference/long-runs/cmaes_flat_robust/best_rescored.yaml   # stage 1's pick
  params: {sigma0: 0.05}
budget:
  max_evaluations: 1000
rescore: {top: 10, runs: 10}

# Start-robustness stage under the servo fidelity fix (env.servo_solve: coupled, 1 ms steps).
# The push-trained pick (configs/experiments/long-runs/cmaes_flat_coupled_robust.yaml) reached 200 m in 28 of 30 long
# runs; both failures were falls about 2 s in, as the gait's amplitude ramp ends. Replayed
# 150 times for 3 s it falls in 7-10% of runs, always between 1.7 and 2.9 s: a start problem
# that 3 runs of 15 s rarely see. So this stage scores 20 runs of 4 s each (the equation-5
# score still rewards distance) from that pick; the long test then judges the whole walk.
# Run: bin/study run configs/experiments/long-runs/cmaes_flat_coupled_start.yaml
study: cmaes_flat_coupled_start
seed: 100
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 20
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 4.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}    # knee amplitude, second half-cycle (paper: 0)
    - {name: Eb, lower: 0.0, upper: 0.5}    # hip roll amplitude, second half-cycle (paper: 0)
    - {name: th, lower: 0.0, upper: 0.5}    # hip pitch phase, cycles (paper: 0)
    - {name: Ky, lower: 0.0, upper: 0.5}    # the heading loop's gain
optimizer:
  name: cmaes
  start: results/reference/long-runs/cmaes_flat_coupled_robust/best_rescored.yaml
  params: {sigma0: 0.03}
budget:
  max_evaluations: 300
rescore: {top: 10, runs: 40}

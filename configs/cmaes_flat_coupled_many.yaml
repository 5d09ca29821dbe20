# Start robustness without losing the steady gait, under the servo fidelity fix (coupled servos,
# 1 ms steps). configs/experiments/long-runs/cmaes_flat_coupled_start.yaml scored 20 runs of 4 s and halved the start
# falls of the push-trained pick but lost the gait later. This stage keeps full 15 s runs and
# scores 8 of them per evaluation (8 starts, each falling ~5% of the time for the pick), from
# the same pick (configs/experiments/long-runs/cmaes_flat_coupled_robust.yaml's rescore pick), sigma 0.03.
# Run: bin/study run configs/cmaes_flat_coupled_many.yaml
study: cmaes_flat_coupled_many
seed: 100
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 8
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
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
rescore: {top: 10, runs: 20}

# A ramp gait for all three engines, second step of the graded recipe: the 5-degree ramp, from
# the 2.5-degree study's cross-engine rescore pick
# (results/reference/engines/cmaes_ramp25_three_engines/best_rescored.yaml). CMA-ES, every
# evaluation walking the same 2 noisy 15 s runs up the ramp on Simbody, MuJoCo and Bullet, each
# at its own default contact settings, scoring the worst engine's mean. The datasheet robot.
# Best 45.8; its rescore pick stops in all 18 unseen runs (docs/results/engines.md).
# Run: bin/study run configs/experiments/engines/cmaes_ramp_three_engines3.yaml
study: cmaes_ramp_three_engines3
seed: 312
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 2
  engines: [simbody, mujoco, bullet]
  engines_combine: worst
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: T, lower: 200, upper: 600}
    - {name: A, lower: -1.0, upper: -0.1}
    - {name: B, lower: -0.4, upper: 0.0}
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: C, lower: 0.2, upper: 3.1}
    - {name: Oj, lower: 0.0, upper: 2.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Kp, lower: -2.0, upper: 2.0}
    - {name: Pr, lower: -0.3, upper: 0.3}
    - {name: Oa, lower: -0.3, upper: 0.3}
optimizer:
  name: cmaes
  start: results/reference/engines/cmaes_ramp25_three_engines/best_rescored.yaml
  params: {sigma0: 0.05}
budget:
  max_evaluations: 120
rescore: {top: 6, runs: 6}

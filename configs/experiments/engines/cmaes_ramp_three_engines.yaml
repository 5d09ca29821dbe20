# A ramp gait for all three engines: CMA-ES from the ramp record
# (configs/gaits/cmaes_ramp_pitch3.yaml, which falls within 1-3 s on MuJoCo and Bullet), every
# evaluation walking the same 2 noisy 15 s runs up the 5-degree ramp on Simbody, MuJoCo and
# Bullet, each at its own default contact settings, and scoring the worst engine's mean. The
# datasheet robot throughout. Run for 180 of its 400 evaluations and stopped: no candidate's
# runs all lasted 6 s (docs/results/engines.md, "Gaits for all three engines").
# Run: bin/study run configs/experiments/engines/cmaes_ramp_three_engines.yaml
study: cmaes_ramp_three_engines
seed: 301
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
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Kp, lower: -2.0, upper: 2.0}
    - {name: Pr, lower: -0.3, upper: 0.3}
optimizer:
  name: cmaes
  start: configs/gaits/cmaes_ramp_pitch3.yaml
  params: {sigma0: 0.1}
budget:
  max_evaluations: 400

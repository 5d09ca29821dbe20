# A downhill gait for the courses (docs/results/courses.md): the flat and ramp records both fall
# within a metre of starting down a 5-degree slope. CMA-ES from the ramp record (pitch loop) on a
# 5-degree downhill ramp, its posture, amplitudes, period and pitch loop free, 4 runs of 15 s per
# evaluation, 150 evaluations.
# Run: bin/study run configs/experiments/course/cmaes_downhill.yaml
study: cmaes_downhill
seed: 100
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 4
  terrain: {type: ramp, ramp_angle_deg: -5.0}   # flat 0.5 m, then down; drift and back rules
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: T, lower: 200, upper: 600}
    - {name: A, lower: -1.0, upper: -0.2}
    - {name: B, lower: -0.4, upper: 0.0}
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: C, lower: 0.2, upper: 3.1}
    - {name: Oj, lower: 0.0, upper: 2.0}
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Kp, lower: -2.0, upper: 2.0}
    - {name: Pr, lower: -0.3, upper: 0.3}
    - {name: Oa, lower: -0.3, upper: 0.3}
optimizer:
  name: cmaes
  start: configs/gaits/cmaes_ramp_pitch3.yaml
  params: {sigma0: 0.1}
budget:
  max_evaluations: 150
rescore: {top: 5, runs: 10}

study: cmaes_ramp_refine
seed: 100
threads: 1
output: results/cmaes_ramp_refine
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3
  terrain:
    type: ramp
    ramp_angle_deg: 5.0
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.005
    friction_rel_stddev: 0.05
optimizer:
  name: cmaes
  params:
    sigma0: 0.050000000000000003
  start:
    - 339.60462374687415
    - -0.24205202854690278
    - -0.0054642797666049625
    - -0.034006783944321606
    - 0.22955192605803426
    - 1.4073103414648251
    - 0.078758089047980831
    - 0.23018060917331376
    - 0.65727224794288508
    - 0.003901847613236099
budget:
  max_evaluations: 1500
  max_generations: 0
  max_wall_seconds: 0

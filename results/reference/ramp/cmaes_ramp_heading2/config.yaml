study: cmaes_ramp_heading2
seed: 100
threads: 0
output: results/cmaes_ramp_heading2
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
  genome:
    - name: Ky
      lower: -3.0
      upper: 3.0
optimizer:
  name: cmaes
  params:
    sigma0: 0.050000000000000003
  start:
    - 274.47499039204877
    - -0.40778123339564853
    - -0.062066127759271839
    - -0.27571352606584698
    - 0.32346095009025788
    - 1.5723390536961097
    - 0.017299992676209405
    - 0.055425786466416639
    - 0.23624041734052073
    - 0.15227780637108757
    - 0.64880646026605326
budget:
  max_evaluations: 1500
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10

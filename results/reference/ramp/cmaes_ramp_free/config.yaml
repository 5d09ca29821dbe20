study: cmaes_ramp_free
seed: 100
threads: 0
output: results/cmaes_ramp_free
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
    - name: Cb
      lower: 0.0
      upper: 1.0
    - name: Eb
      lower: 0.0
      upper: 0.5
    - name: th
      lower: 0.0
      upper: 0.5
optimizer:
  name: cmaes
  params:
    sigma0: 0.10000000000000001
  start:
    - 293.53115387070528
    - -0.46153673383350446
    - -0.095173530171046128
    - -0.25805803303540475
    - 0.36854376761032426
    - 1.5671703475711993
    - 0.0022388171714529436
    - 0.10730266836805998
    - 0.27383254729035483
    - 0.12125738014168709
    - 0
    - 0
    - 0
    - 0.4619594963272764
budget:
  max_evaluations: 2000
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10

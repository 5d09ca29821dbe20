study: cmaes_flat_three_engines_gait_start
seed: 306
threads: 1
output: results/cmaes_flat_three_engines_gait_start
checkpoint_every: 1
problem:
  type: walking
  runs: 3
  engines:
    - simbody
    - mujoco
    - bullet
  engines_combine: worst
  terrain:
    type: flat
  env:
    servo_solve: coupled
    integrator:
      step: 0.001
    profile: datasheet
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
    start_pose: gait
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.005
    friction_rel_stddev: 0.05
  genome:
    - name: Cb
      lower: 0.0
      upper: 1.0
    - name: Eb
      lower: 0.0
      upper: 0.5
    - name: th
      lower: 0.0
      upper: 0.5
    - name: Ky
      lower: 0.0
      upper: 0.5
    - name: Kp
      lower: -0.5
      upper: 0.5
    - name: Pr
      lower: -0.1
      upper: 0.1
    - name: Kd
      lower: 0.0
      upper: 0.025
    - name: Oa
      lower: -0.1
      upper: 0.1
optimizer:
  name: cmaes
  params:
    sigma0: 0.10000000000000001
  start:
    - 246.08825767430017
    - -0.38778341554845164
    - -0.20871335688583353
    - -0.46039795861934796
    - 0.3360197338485108
    - 1.6854317073081422
    - 0.11372736176081619
    - 0.48272102814167994
    - 0.90882759671467073
    - 0.16232041328136598
    - 0.017763626090634577
    - 0.31930097508952304
    - 0.074670896713999527
    - 0.28407471344495916
    - 0
    - 0
    - 0
    - 0
budget:
  max_evaluations: 200
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 8
  runs: 6

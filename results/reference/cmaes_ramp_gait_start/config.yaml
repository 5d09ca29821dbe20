study: cmaes_ramp_gait_start
seed: 100
threads: 0
output: results/cmaes_ramp_gait_start
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the physics of sessions 1-6
  runs: 3
  terrain:
    type: ramp
    ramp_angle_deg: 5.0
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
    sigma0: 0.050000000000000003
  start:
    - 245.55685364007874
    - -0.44140233229850845
    - -0.19999412871599903
    - -0.19373592575481791
    - 0.33049305142006435
    - 1.4599472639347859
    - 0.15120599847642538
    - 0.066099970307959902
    - 0.18266699454488305
    - 0.052158023068239613
    - 0.15197295504028402
    - 0.058966137541592502
    - 0.25244142962847305
    - 0.75569199915483898
budget:
  max_evaluations: 1500
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10

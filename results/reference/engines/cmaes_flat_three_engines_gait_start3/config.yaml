study: cmaes_flat_three_engines_gait_start3
seed: 308
threads: 2
output: results/cmaes_flat_three_engines_gait_start3
checkpoint_every: 1
problem:
  type: walking
  runs: 4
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
    sigma0: 0.029999999999999999
  start:
    - 243.06708921106758
    - -0.24935528757857883
    - -0.16324794638146251
    - -0.42856148934330607
    - 0.29509561920288185
    - 1.6290406235154045
    - 0.13203571518791257
    - 0.51763694306085306
    - 0.61811799582506144
    - 0.21254569180111585
    - 0.03131150048460532
    - 0.15346729195520273
    - 0.044554522534548877
    - 0.37352745161025352
    - -0.20834527166822137
    - -0.0044511084357798658
    - 0.0041338641670915456
    - 0.034598072660238538
budget:
  max_evaluations: 160
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 8
  runs: 6

study: cmaes_flat_three_engines3
seed: 303
threads: 2
output: results/cmaes_flat_three_engines3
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
optimizer:
  name: cmaes
  params:
    sigma0: 0.040000000000000001
  start:
    - 312.6908063076969
    - -0.21836113191939099
    - -0.20508879844625619
    - -0.49607498985177439
    - 0.46750379199529418
    - 1.7067374728846538
    - 0.096283030449346177
    - 0.40661559616305754
    - 0.86318640508229549
    - 0.32248171606901976
    - 0.015199631852368427
    - 0.24531845991989309
    - 0.14217391070952548
    - 0.40574347744874817
budget:
  max_evaluations: 200
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 8
  runs: 6

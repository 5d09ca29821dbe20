study: cmaes_flat_three_engines4
seed: 304
threads: 2
output: results/cmaes_flat_three_engines4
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
    sigma0: 0.050000000000000003
  start:
    - 284.6899069884517
    - -0.22189240727678872
    - -0.18422189514516851
    - -0.47823199868907224
    - 0.46300623951468328
    - 1.6964575675946381
    - 0.10547451280756823
    - 0.46821288729917049
    - 0.90958440287139875
    - 0.31890796927424142
    - 0.0050304775395809808
    - 0.23610276356001766
    - 0.10852096806904736
    - 0.39450568048944157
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

study: cmaes_ramp_three_engines3
seed: 312
threads: 1
output: results/cmaes_ramp_three_engines3
checkpoint_every: 1
problem:
  type: walking
  runs: 2
  engines:
    - simbody
    - mujoco
    - bullet
  engines_combine: worst
  terrain:
    type: ramp
    ramp_angle_deg: 5.0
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
    - name: T
      lower: 200
      upper: 600
    - name: A
      lower: -1.0
      upper: -0.1
    - name: B
      lower: -0.4
      upper: 0.0
    - name: Oc
      lower: -1.0
      upper: 0.0
    - name: C
      lower: 0.2
      upper: 3.1
    - name: Oj
      lower: 0.0
      upper: 2.0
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
      lower: -3.0
      upper: 3.0
    - name: Kp
      lower: -2.0
      upper: 2.0
    - name: Pr
      lower: -0.3
      upper: 0.3
    - name: Oa
      lower: -0.3
      upper: 0.3
optimizer:
  name: cmaes
  params:
    sigma0: 0.050000000000000003
  start:
    - 295.0554532826115
    - -0.17857915129856228
    - -0.178521571340164
    - -0.48400409557636581
    - 0.33392630481479041
    - 1.7208005365409798
    - 0.080153285904399893
    - 0.50566691919476259
    - 0.81905475634422276
    - 0.25508949974867329
    - 0.071784342928818079
    - 0.20277919490007401
    - 0.17078112360057016
    - 1.0222465891409067
    - -0.14023703977065827
    - -0.013495620568132416
    - 0.024997880842727804
budget:
  max_evaluations: 120
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 6
  runs: 6

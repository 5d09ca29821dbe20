study: cmaes_library_steep_descent
seed: 421
threads: 1
output: results/cmaes_library_steep_descent
checkpoint_every: 1
problem:
  type: walking
  runs: 8
  terrain:
    type: course
    segments:
      - length: 2
      - length: 2
        angle_deg: -5
      - length: 2
        angle_deg: -6.5
      - length: 3
        angle_deg: -8
      - length: 2
  library:
    flat: configs/gaits/course_flat_gait_noise.yaml
    up: configs/gaits/course_up_gait.yaml
    down: configs/gaits/course_down_gait.yaml
    switch:
      Su: 0.04970175184156001
      Sd: 0.05489284087353374
      Sf: 0.03689104868715068
      Sb: 1.0221228731416345
      Sc: 2.225801031146335
      Zf: -0.002476695643189919
      Zu: 0
      Zd: 0.0001642617001690258
  env:
    servo_solve: coupled
    integrator:
      step: 0.001
    profile: datasheet
  episode:
    control_tick: 0.025
    time_limit: 30.0
    fall_drop: 0.15
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.005
    friction_rel_stddev: 0.05
  genome:
    - name: Sd
      lower: 0.01
      upper: 0.09
    - name: down.T
      lower: 200
      upper: 600
    - name: down.A
      lower: -1.0
      upper: -0.2
    - name: down.B
      lower: -0.4
      upper: 0.0
    - name: down.Oc
      lower: -1.0
      upper: 0.0
    - name: down.Oj
      lower: 0.0
      upper: 2.0
    - name: down.Oa
      lower: -0.3
      upper: 0.3
    - name: down.Kp
      lower: -2.0
      upper: 2.0
    - name: down.Pr
      lower: -0.3
      upper: 0.3
    - name: down.Kd
      lower: 0.0
      upper: 0.025
    - name: Su
      fixed: 0.05739915831694839
    - name: Sf
      fixed: 0.0349290502975463
    - name: Sb
      fixed: 0.8419300721208303
    - name: Sc
      fixed: 2.320839720249557
    - name: up.T
      fixed: 238.37504183936113
    - name: up.Oc
      fixed: -0.5359568430013169
    - name: up.Oa
      fixed: -0.01726613326061044
    - name: up.Kp
      fixed: -0.16442225812186084
    - name: up.Pr
      fixed: -0.09044220533404768
    - name: up.Kd
      fixed: 0.009527247422321474
optimizer:
  name: cmaes
  params:
    sigma0: 0.029999999999999999
  start:
    - 233.72738007452941
    - -0.32376597202449475
    - -0.2203721882669068
    - -0.37883507546215622
    - 1.6847181835468814
    - 0.38681338173763846
    - -0.046028153491298074
    - 0.012569858343084656
    - 0.097321390351048087
    - 0.052312979115530754
budget:
  max_evaluations: 100
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 4
  runs: 20

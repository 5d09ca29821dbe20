study: cmaes_library_crest
seed: 331
threads: 1
output: results/cmaes_library_crest
checkpoint_every: 1
problem:
  type: walking
  runs: 16
  terrain:
    type: course
    random:
      seeds:
        - 101
        - 1100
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
    time_limit: 40.0
    fall_drop: 0.15
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.005
    friction_rel_stddev: 0.05
  genome:
    - name: Sw
      lower: 2
      upper: 20
    - name: Sk
      lower: 0.0
      upper: 0.08
    - name: Sg
      lower: 0.0
      upper: 1.0
    - name: Sj
      lower: 0.02
      upper: 1.0
    - name: Sd
      lower: 0.01
      upper: 0.09
    - name: Sb
      lower: 0.05
      upper: 1.5
    - name: Sc
      lower: 0.5
      upper: 3.49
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
    - name: down.T
      fixed: 233.7273800745294
    - name: down.Oc
      fixed: -0.3788350754621562
    - name: down.Oa
      fixed: 0.09732139035104809
optimizer:
  name: cmaes
  params:
    sigma0: 0.050000000000000003
  start:
    - 0.38681338173763846
    - -0.046028153491298074
    - 0.012569858343084656
    - 0.052312979115530754
    - 0.84193007212083026
    - 2.3208397202495572
    - 10
    - 0
    - 0
    - 0.10000000000000001
budget:
  max_evaluations: 100
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 4
  runs: 40

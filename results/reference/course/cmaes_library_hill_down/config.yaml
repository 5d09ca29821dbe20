study: cmaes_library_hill_down
seed: 103
threads: 2
output: results/cmaes_library_hill_down
checkpoint_every: 1
problem:
  type: walking
  runs: 8
  terrain:
    type: course
    course: hill
  library:
    flat: configs/gaits/course_flat_gait.yaml
    up: configs/gaits/course_up_gait.yaml
    down: configs/gaits/course_flat_gait.yaml
    switch:
      Su: 0.04970175184156001
      Sd: 0.044
      Sf: 0.03689104868715068
      Sb: 1.0221228731416345
      Sc: 2.225801031146335
      Zf: -0.002476695643189919
      Zu: 0
      Zd: 0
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
    - name: Sd
      lower: 0.0
      upper: 0.1
    - name: Zd
      lower: -0.06
      upper: 0.04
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
    - name: down.C
      lower: 0.0
      upper: 3.1
    - name: down.Oj
      lower: 0.0
      upper: 2.0
    - name: down.Ky
      lower: -3.0
      upper: 3.0
    - name: down.Cb
      lower: 0.0
      upper: 1.0
    - name: down.Kp
      lower: -2.0
      upper: 2.0
    - name: down.Pr
      lower: -0.3
      upper: 0.3
    - name: down.Oa
      lower: -0.3
      upper: 0.3
optimizer:
  name: cmaes
  params:
    sigma0: 0.029999999999999999
  start:
    - 240.00076722778371
    - -0.33433875872852437
    - -0.2519992871653316
    - -0.40144909345104662
    - 0.21181418002185329
    - 1.6459918487545164
    - 0.31001921779437336
    - 0.40413293214168311
    - 0.10486225506332048
    - -0.017081753654023035
    - 0.053133496885554243
    - 0.043999999999999997
    - 0
budget:
  max_evaluations: 480
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 20

study: cmaes_library_hill_down40
seed: 104
threads: 2
output: results/cmaes_library_hill_down40
checkpoint_every: 1
problem:
  type: walking
  runs: 40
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
    sigma0: 0.02
  start:
    - 239.65477066158496
    - -0.32619375055968836
    - -0.23671746611385991
    - -0.40661676864956409
    - 0.13517030735523503
    - 1.6688903156251116
    - 0.31037666957927951
    - 0.17949215820249798
    - 0.30530787493855804
    - -0.022424354647620159
    - 0.07911644933013201
    - 0.051755690958654399
    - 0.0036381892562525192
budget:
  max_evaluations: 300
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 40

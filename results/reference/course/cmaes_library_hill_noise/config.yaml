study: cmaes_library_hill_noise
seed: 109
threads: 2
output: results/cmaes_library_hill_noise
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
    target_stddev: 0.0075
    friction_rel_stddev: 0.05
  genome:
    - name: T
      lower: 200
      upper: 600
    - name: A
      lower: -1.0
      upper: -0.2
    - name: B
      lower: -0.4
      upper: 0.0
    - name: Oc
      lower: -1.0
      upper: 0.0
    - name: C
      lower: 0.0
      upper: 3.1
    - name: Cb
      lower: 0.0
      upper: 1.0
    - name: Oj
      lower: 0.0
      upper: 2.0
    - name: E
      lower: 0.0
      upper: 0.5
    - name: Eb
      lower: 0.0
      upper: 0.5
    - name: Kp
      lower: -2.0
      upper: 2.0
    - name: Pr
      lower: -0.3
      upper: 0.3
    - name: Oa
      lower: -0.3
      upper: 0.3
    - name: Kd
      lower: 0.0
      upper: 0.025
    - name: up.Kd
      lower: 0.0
      upper: 0.025
    - name: down.Kd
      lower: 0.0
      upper: 0.025
optimizer:
  name: cmaes
  params:
    sigma0: 0.01
  start:
    - 240.00076722778371
    - -0.33433875872852437
    - -0.2519992871653316
    - -0.40144909345104662
    - 0.21181418002185329
    - 1.6459918487545164
    - 0.20275613939016884
    - 0.31001921779437336
    - 0.086054353516367116
    - 0.10486225506332048
    - -0.017081753654023035
    - 0.01
    - 0.053133496885554243
    - 0.01
    - 0.01
budget:
  max_evaluations: 150
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 40

study: cmaes_library_hill_loops
seed: 105
threads: 2
output: results/cmaes_library_hill_loops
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
    target_stddev: 0.005
    friction_rel_stddev: 0.05
  genome:
    - name: Kp
      lower: -2.0
      upper: 2.0
    - name: Pr
      lower: -0.3
      upper: 0.3
    - name: Ky
      lower: -3.0
      upper: 3.0
    - name: Kl
      lower: -3.0
      upper: 3.0
    - name: down.Kp
      lower: -2.0
      upper: 2.0
    - name: down.Pr
      lower: -0.3
      upper: 0.3
    - name: Sb
      lower: 0.0
      upper: 1.5
optimizer:
  name: cmaes
  params:
    sigma0: 0.029999999999999999
  start:
    - 0.40413293214168311
    - 0.076988843307251642
    - 0.10486225506332048
    - -0.017081753654023035
    - 0.27543459021765937
    - -0.022564053322517597
    - 1.0221228731416345
budget:
  max_evaluations: 200
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 40

study: cmaes_library_hill_noise_down
seed: 111
threads: 2
output: results/cmaes_library_hill_noise_down
checkpoint_every: 1
problem:
  type: walking
  runs: 40
  terrain:
    type: course
    segments:
      - length: 2
      - length: 3
        angle_deg: -5
      - length: 2
      - length: 3
        angle_deg: 5
      - length: 2
      - length: 3
        angle_deg: -5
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
    time_limit: 40.0
    fall_drop: 0.15
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.0075
    friction_rel_stddev: 0.05
  genome:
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
    - name: down.Cb
      lower: 0.0
      upper: 1.0
    - name: down.Oj
      lower: 0.0
      upper: 2.0
    - name: down.Kp
      lower: -2.0
      upper: 2.0
    - name: down.Pr
      lower: -0.3
      upper: 0.3
    - name: down.Oa
      lower: -0.3
      upper: 0.3
    - name: down.Kd
      lower: 0.0
      upper: 0.025
    - name: up.Kd
      lower: 0.0
      upper: 0.025
optimizer:
  name: cmaes
  params:
    sigma0: 0.01
  start:
    - 0.010281350890380611
    - 245.83304456532255
    - -0.32376597202449475
    - -0.2203721882669068
    - -0.3952968255390984
    - 0.18604774372078672
    - 1.6847181835468814
    - 0.34015180048122645
    - 0.27543459021765937
    - -0.022564053322517597
    - 0.010443915149226348
    - 0.088563592193445062
budget:
  max_evaluations: 120
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 40

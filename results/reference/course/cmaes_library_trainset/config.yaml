study: cmaes_library_trainset
seed: 311
threads: 1
output: results/cmaes_library_trainset
checkpoint_every: 1
problem:
  type: walking
  runs: 16
  terrain:
    type: course
    random:
      seeds:
        - 101
        - 116
      per_run: true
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
    - name: Su
      lower: 0.02
      upper: 0.09
    - name: Sd
      lower: 0.01
      upper: 0.09
    - name: Sf
      lower: 0.005
      upper: 0.05
    - name: Sb
      lower: 0.05
      upper: 1.5
    - name: Sc
      lower: 0.5
      upper: 3.49
    - name: up.T
      lower: 200
      upper: 600
    - name: up.Oc
      lower: -1.0
      upper: 0.0
    - name: up.Oa
      lower: -0.3
      upper: 0.3
    - name: up.Kp
      lower: -2.0
      upper: 2.0
    - name: up.Pr
      lower: -0.3
      upper: 0.3
    - name: down.T
      lower: 200
      upper: 600
    - name: down.Oc
      lower: -1.0
      upper: 0.0
    - name: down.Oa
      lower: -0.3
      upper: 0.3
    - name: down.Kp
      lower: -2.0
      upper: 2.0
    - name: down.Pr
      lower: -0.3
      upper: 0.3
    - name: up.Kd
      lower: 0.0
      upper: 0.025
    - name: down.Kd
      lower: 0.0
      upper: 0.025
optimizer:
  name: cmaes
  params:
    sigma0: 0.040000000000000001
  start:
    - 231.77101421357338
    - -0.57018871259501247
    - -0.22250476660737295
    - -0.11451507041771047
    - 0.010281350890380611
    - 0
    - 245.83304456532255
    - -0.3952968255390984
    - 0.27543459021765937
    - -0.022564053322517597
    - 0.010443915149226348
    - 0.088563592193445062
    - 0.049701751841560012
    - 0.054892840873533737
    - 0.036891048687150679
    - 1.0221228731416345
    - 2.225801031146335
budget:
  max_evaluations: 96
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 4
  runs: 40

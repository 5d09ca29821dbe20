study: cmaes_library_rolling_crest2
seed: 223
threads: 2
output: results/cmaes_library_rolling_crest2
checkpoint_every: 1
problem:
  type: walking
  runs: 6
  terrain:
    type: course
    course: rolling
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
    - name: St
      lower: 0.0
      upper: 3.0
    - name: Sl
      lower: 0.0
      upper: 3.49
    - name: Ss
      lower: 0.0
      upper: 2.49
    - name: Kd
      lower: 0.0
      upper: 0.025
    - name: up.Kd
      lower: 0.0
      upper: 0.025
    - name: down.Kd
      lower: 0.0
      upper: 0.025
    - name: down.Kp
      lower: -2.0
      upper: 2.0
    - name: down.Pr
      lower: -0.3
      upper: 0.3
optimizer:
  name: cmaes
  params:
    sigma0: 0.050000000000000003
  start:
    - 0.0110773818076972
    - 0.011824720635403213
    - 0.27543459021765937
    - -0.022564053322517597
    - 0.017391478394320273
    - 0.048075242281458944
    - 0.046092159474168823
    - 0.045921797535534131
    - 1.0497296835623235
    - 2.3596977110986561
    - 0.49593790518377961
    - 0.78157495510683517
    - 0.93063904330864333
budget:
  max_evaluations: 66
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 3
  runs: 20

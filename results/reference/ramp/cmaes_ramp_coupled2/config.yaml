study: cmaes_ramp_coupled2
seed: 100
threads: 1
output: results/cmaes_ramp_coupled2
checkpoint_every: 1
problem:
  type: walking
  runs: 3
  terrain:
    type: ramp
    ramp_angle_deg: 5.0
  env:
    servo_solve: coupled
    integrator:
      step: 0.001
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.005
    friction_rel_stddev: 0.05
  genome:
    - name: Oc
      lower: -1.0
      upper: 0.0
    - name: Ky
      lower: -3.0
      upper: 3.0
    - name: Cb
      lower: 0.0
      upper: 1.0
    - name: Eb
      lower: 0.0
      upper: 0.5
    - name: th
      lower: 0.0
      upper: 0.5
optimizer:
  name: cmaes
  params:
    sigma0: 0.10000000000000001
  start:
    - 283.57290140189917
    - -0.4287741927978348
    - -0.22065251494709248
    - -0.47608983445046626
    - 0.42933962705209883
    - 1.6144205283673065
    - 0.093495040069036237
    - 0.36509972108077321
    - 0.93663386275180804
    - 0.16416320122573036
    - 0.027893510660476385
    - 0.24879706088933567
    - 0.090687231960205922
    - 0.39773817257685629
budget:
  max_evaluations: 600
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10

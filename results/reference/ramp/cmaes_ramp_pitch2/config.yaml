study: cmaes_ramp_pitch2
seed: 100
threads: 0
output: results/cmaes_ramp_pitch2
checkpoint_every: 1
problem:
  type: walking
  runs: 5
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
    - name: Kp
      lower: -2.0
      upper: 2.0
    - name: Pr
      lower: -0.3
      upper: 0.3
optimizer:
  name: cmaes
  params:
    sigma0: 0.029999999999999999
  start:
    - 229.53008155841587
    - -0.28302843563431268
    - -0.24444592666944767
    - -0.62402928527116364
    - 0.20000000000000001
    - 1.7713492448861949
    - 0.11918552812155384
    - 0.3505468845274578
    - 0.79057312048810313
    - 0.15223550618592988
    - 0.069954563530101876
    - 0.19055671880932418
    - 0.10136188535981411
    - 0.94084194431214252
    - -0.066650262827246509
    - -0.077463127833044154
budget:
  max_evaluations: 600
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10

study: cmaes_ramp_pitch3
seed: 100
threads: 0
output: results/cmaes_ramp_pitch3
checkpoint_every: 1
problem:
  type: walking
  runs: 8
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
    sigma0: 0.02
  start:
    - 246.87995223092042
    - -0.29562302252111727
    - -0.2552953807690499
    - -0.61410576145628126
    - 0.29110940089164256
    - 1.7368016848959051
    - 0.13883566575975023
    - 0.4205575416797116
    - 0.78926609283039317
    - 0.15826706578582328
    - 0.099462302770185557
    - 0.18467771519833012
    - 0.084096990113596587
    - 0.74376882429925439
    - -0.099314959344083631
    - -0.065964154168720757
budget:
  max_evaluations: 400
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10

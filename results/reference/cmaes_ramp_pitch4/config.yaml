study: cmaes_ramp_pitch4
seed: 100
threads: 0
output: results/cmaes_ramp_pitch4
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
    time_limit: 30.0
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
    - name: Kl
      lower: -1.0
      upper: 1.0
optimizer:
  name: cmaes
  params:
    sigma0: 0.02
  start:
    - 237.2575927545972
    - -0.29087571301585202
    - -0.2783315246771369
    - -0.62783833316261306
    - 0.28519017442288502
    - 1.7329848229025095
    - 0.099413313463162151
    - 0.41476952969444986
    - 0.77406593967072446
    - 0.16911409571414507
    - 0.1207747599329117
    - 0.20109835622867397
    - 0.072537927539049599
    - 0.87320762230342952
    - 0
    - -0.21585462802070032
    - -0.067335277209269712
budget:
  max_evaluations: 300
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10

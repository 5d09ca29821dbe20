study: cmaes_ramp_pitch
seed: 100
threads: 0
output: results/cmaes_ramp_pitch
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
    - name: Kp
      lower: -2.0
      upper: 2.0
    - name: Pr
      lower: -0.3
      upper: 0.3
optimizer:
  name: cmaes
  params:
    sigma0: 0.050000000000000003
  start:
    - 247.49020779774906
    - -0.29313880925049762
    - -0.27495251363298034
    - -0.52897404897752853
    - 0.31455474219887697
    - 1.7347933129338309
    - 0.10234062905576161
    - 0.36623213769567964
    - 0.86869658406673911
    - 0.20946769638064364
    - 0
    - 0.26526378079103913
    - 0.18627716520690935
    - 0.54428001995735542
    - 0
    - 0
budget:
  max_evaluations: 600
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10

study: cmaes_ramp_coupled3
seed: 100
threads: 0
output: results/cmaes_ramp_coupled3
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
    sigma0: 0.050000000000000003
  start:
    - 275.73243659486127
    - -0.31067059419683907
    - -0.23924390854305122
    - -0.50496893051919856
    - 0.46199593891554069
    - 1.7075444963974604
    - 0.086907813512230467
    - 0.29442359813284424
    - 0.95488370934264832
    - 0.25747278848398786
    - 0
    - 0.32787366711586557
    - 0.18801772879812886
    - 0.83404200145508689
budget:
  max_evaluations: 600
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10

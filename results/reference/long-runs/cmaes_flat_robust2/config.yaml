study: cmaes_flat_robust2
seed: 100
threads: 0
output: results/cmaes_flat_robust2
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 5
  terrain:
    type: flat
  episode:
    control_tick: 0.025
    time_limit: 30.0
    fall_drop: 0.15
    start_pose: gait
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.005
    friction_rel_stddev: 0.05
    push_stddev: 1.5
  genome:
    - name: Cb
      lower: 0.0
      upper: 1.0
    - name: Eb
      lower: 0.0
      upper: 0.5
    - name: th
      lower: 0.0
      upper: 0.5
    - name: Ky
      lower: 0.0
      upper: 0.5
optimizer:
  name: cmaes
  params:
    sigma0: 0.050000000000000003
  start:
    - 236.08873727287806
    - -0.36489759287430812
    - -0.1146544384710399
    - -0.47268177100359693
    - 0.43751561548272716
    - 1.6457636244692837
    - 0.12524149859739264
    - 0.70492406198063495
    - 0.82450404789729637
    - 0.21214767432714393
    - 0.021465918322257554
    - 0.15835833942344851
    - 0.11031463765229474
    - 0.23778046636599481
budget:
  max_evaluations: 1000
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10

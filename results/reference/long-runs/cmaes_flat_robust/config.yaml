study: cmaes_flat_robust
seed: 100
threads: 0
output: results/cmaes_flat_robust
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
    - 328.18865161293718
    - -0.41301862007449186
    - -0.080611051509593523
    - -0.5
    - 0.46693788062827773
    - 1.725752355839802
    - 0.049083748997806341
    - 0.5152719031691706
    - 0.64125459575550903
    - 0.20102699020642426
    - 0
    - 0
    - 0
    - 0.10000000000000001
budget:
  max_evaluations: 1000
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10

study: cmaes_flat_free
seed: 100
threads: 0
output: results/cmaes_flat_free
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3
  terrain:
    type: flat
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.005
    friction_rel_stddev: 0.05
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
optimizer:
  name: cmaes
  params:
    sigma0: 0.10000000000000001
  start:
    - 334.03253909292476
    - -0.41296612881987882
    - -0.11225368217079207
    - -0.48941289396245968
    - 0.36544799985947374
    - 1.7040187405448732
    - 0.070989720166188167
    - 0.51991277074482822
    - 0.5650021593044976
    - 0.17531073333256963
    - 0
    - 0
    - 0
budget:
  max_evaluations: 2000
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10

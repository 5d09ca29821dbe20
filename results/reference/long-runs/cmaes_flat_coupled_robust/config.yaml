study: cmaes_flat_coupled_robust
seed: 100
threads: 0
output: results/cmaes_flat_coupled_robust
checkpoint_every: 1
problem:
  type: walking
  runs: 3
  terrain:
    type: flat
  env:
    servo_solve: coupled
    integrator:
      step: 0.001
  episode:
    control_tick: 0.025
    time_limit: 20.0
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
    - 245.82219727295788
    - -0.39041188519394421
    - -0.19841473260868364
    - -0.48821299862879763
    - 0.36272479474538666
    - 1.6211330033406515
    - 0.10976702431828633
    - 0.56731380553676902
    - 0.89448802509154324
    - 0.17063995901955401
    - 0.023191624579011843
    - 0.2207955275581244
    - 0.054616249380160756
    - 0.30499254192216441
budget:
  max_evaluations: 300
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10

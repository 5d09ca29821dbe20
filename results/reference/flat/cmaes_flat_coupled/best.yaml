name: cmaes_flat_coupled_best
source: study cmaes_flat_coupled, evaluation 761 (generation 70)
fitness: 319.8880268262048
genes:
  T: 245.82219727295788
  A: -0.3904118851939442
  B: -0.19841473260868364
  Oc: -0.48821299862879763
  C: 0.36272479474538666
  Oj: 1.6211330033406515
  tj: 0.10976702431828633
  Dp: 0.567313805536769
  Dn: 0.8944880250915432
  E: 0.170639959019554
  th: 0.023191624579011843
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.2207955275581244
  Eb: 0.054616249380160756
  Ky: 0.3049925419221644
  Kl: 0
problem:
  type: walking
  runs: 3
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: 0.0, upper: 0.5}

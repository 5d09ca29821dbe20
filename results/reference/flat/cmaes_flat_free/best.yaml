name: cmaes_flat_free_best
source: study cmaes_flat_free, evaluation 1964 (generation 179)
fitness: 317.73369613811997
genes:
  T: 345.29555428013634
  A: -0.595539453433127
  B: -0.26516770508302034
  Oc: -0.4986471831880129
  C: 0.35150177127404064
  Oj: 1.4991964808219425
  tj: 0.1714987843902604
  Dp: 0.9026955692660547
  Dn: 0.6171964680880959
  E: 0.2656552588499421
  th: 0.08504129923630456
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.3542245209798622
  Eb: 0.06802161943574762
  Ky: 0
  Kl: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}

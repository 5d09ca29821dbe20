name: cmaes_flat_wide_best
source: study cmaes_flat_wide, evaluation 2208 (generation 221)
fitness: 212.9071315347992
genes:
  T: 477.9718437492849
  A: -0.5454098954667232
  B: -0.24577393302572478
  Oc: -0.8500764961657382
  C: 0.11206561512940187
  Oj: 1.8469645040876141
  tj: 0.22695088042041003
  Dp: 0.5571440096096062
  Dn: 1.2911340428416374
  E: 0.14965654014752222
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the physics of sessions 1-6
  runs: 3
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: C, lower: 0.0, upper: 3.1}
    - {name: Dp, lower: 0.0, upper: 1.5}
    - {name: Dn, lower: 0.0, upper: 1.5}

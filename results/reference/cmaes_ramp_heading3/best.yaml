name: cmaes_ramp_heading3_best
source: study cmaes_ramp_heading3, evaluation 1204 (generation 110)
fitness: 141.2203464761806
genes:
  T: 270.0406275192048
  A: -0.41782352999282046
  B: -0.0684076955753839
  Oc: -0.1844713242760066
  C: 0.3443835456691975
  Oj: 1.5271811202977363
  tj: 0.012703375691020506
  Dp: 0.020028126027320164
  Dn: 0.251788251313096
  E: 0.15225114431532283
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0.6353375216281552
  Kl: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the physics of sessions 1-6
  runs: 3
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Ky, lower: -3.0, upper: 3.0}

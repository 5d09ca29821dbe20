name: cmaes_ramp_lateral_best
source: study cmaes_ramp_lateral, evaluation 1415 (generation 129)
fitness: 141.83112715725167
genes:
  T: 297.61819185950924
  A: -0.46146058710185167
  B: -0.0534564882171919
  Oc: -0.2385893782440705
  C: 0.36879009461459134
  Oj: 1.5713607334294204
  tj: 0.0056579542834934785
  Dp: 0.049880146323914146
  Dn: 0.22128239247671813
  E: 0.08147560334204292
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0.4969247165260615
  Kl: -0.008760111974440932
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
    - {name: Kl, lower: -2.0, upper: 2.0}

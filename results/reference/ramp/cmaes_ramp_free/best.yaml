name: cmaes_ramp_free_best
source: study cmaes_ramp_free, evaluation 1966 (generation 179)
fitness: 226.72168401676595
genes:
  T: 271.0061149757704
  A: -0.5090348395007931
  B: -0.1649046596411834
  Oc: -0.31982760741025246
  C: 0.30414497735889323
  Oj: 1.5625555458929958
  tj: 0.10056169986202217
  Dp: 0.01461778395591573
  Dn: 0.1912470020548716
  E: 0.08702345567804083
  th: 0.08323459273727499
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.07836259626960293
  Eb: 0.11534987676281398
  Ky: 0.7946605305409324
  Kl: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}

name: cmaes_ramp_warm_best
source: study cmaes_ramp_warm, evaluation 1224 (generation 123)
fitness: 104.37058343051608
genes:
  T: 339.60462374687415
  A: -0.24205202854690278
  B: -0.0054642797666049625
  Oc: -0.034006783944321606
  C: 0.22955192605803426
  Oj: 1.4073103414648251
  tj: 0.07875808904798083
  Dp: 0.23018060917331376
  Dn: 0.6572722479428851
  E: 0.003901847613236099
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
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

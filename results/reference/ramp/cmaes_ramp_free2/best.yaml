name: cmaes_ramp_free2_best
source: study cmaes_ramp_free2, evaluation 1320 (generation 121)
fitness: 270.2462715519643
genes:
  T: 244.20638842833307
  A: -0.4057159429542997
  B: -0.19271831305604603
  Oc: -0.21403483500695913
  C: 0.27762176865055643
  Oj: 1.4619041404778015
  tj: 0.12630889878953977
  Dp: 0.13451735667220932
  Dn: 0.21430196545551547
  E: 0.08073510396405635
  th: 0.13595272722435414
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.15496655350115054
  Eb: 0.1488235853205845
  Ky: 0.7746481477583007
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

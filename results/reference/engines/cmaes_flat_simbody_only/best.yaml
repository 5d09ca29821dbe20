name: cmaes_flat_simbody_only_best
source: study cmaes_flat_simbody_only, evaluation 331 (generation 31)
fitness: 334.2982063488024
genes:
  T: 245.19885640875015
  A: -0.35919979142383385
  B: -0.28988339155653337
  Oc: -0.4484380826595985
  C: 0.4967724422017768
  Oj: 1.5711227453524501
  tj: 0.1310486699454415
  Dp: 0.4198346120355831
  Dn: 0.7579183570294252
  E: 0.1532057491553456
  th: 0.027050830726930236
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.27199450624390253
  Eb: 0.07401268816297008
  Ky: 0.25951288020615965
  Kl: 0
  Kp: 0
  Pr: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 2
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}, profile: datasheet}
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

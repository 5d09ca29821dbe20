name: cmaes_ramp25_three_engines_best
source: study cmaes_ramp25_three_engines, evaluation 296 (generation 25)
fitness: 99.16470694538151
genes:
  T: 287.45861270851725
  A: -0.19834644481515074
  B: -0.16661264561847783
  Oc: -0.4515359749790513
  C: 0.2877171878626952
  Oj: 1.685806784534414
  tj: 0.08141800855207777
  Dp: 0.461422728380072
  Dn: 0.8325698927577752
  E: 0.24863595090666624
  th: 0.08894629673134366
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.17931050325472495
  Eb: 0.1424717666763146
  Ky: 0.8153742721201929
  Kl: 0
  Kp: -0.3366446655128652
  Pr: -0.016939571607413773
  Kd: 0
  Kr: 0
  Oa: 0.037355224575779555
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 2
  engines: [simbody, mujoco, bullet]
  engines_combine: worst
  terrain: {type: ramp, ramp_angle_deg: 2.5}
  env: {servo_solve: coupled, integrator: {step: 0.001}, profile: datasheet}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: T, lower: 200, upper: 600}
    - {name: A, lower: -1.0, upper: -0.1}
    - {name: B, lower: -0.4, upper: 0.0}
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: C, lower: 0.2, upper: 3.1}
    - {name: Oj, lower: 0.0, upper: 2.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Kp, lower: -2.0, upper: 2.0}
    - {name: Pr, lower: -0.3, upper: 0.3}
    - {name: Oa, lower: -0.3, upper: 0.3}

name: cmaes_flat_three_engines_best
source: study cmaes_flat_three_engines, evaluation 285 (generation 26)
fitness: 121.39590582597401
genes:
  T: 348.5502408137306
  A: -0.29907184159454014
  B: -0.18669566211157568
  Oc: -0.4886786653597664
  C: 0.24438633586448805
  Oj: 1.745973896371548
  tj: 0.08628347051043965
  Dp: 0.43764700981942395
  Dn: 0.8847496792875015
  E: 0.2602977886741342
  th: 0.05507266522622525
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.30409125364173195
  Eb: 0.14213485205953655
  Ky: 0.28847004668043386
  Kl: 0
  Kp: 0
  Pr: 0
  Kd: 0
  Kr: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 2
  engines: [simbody, mujoco, bullet]
  engines_combine: worst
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

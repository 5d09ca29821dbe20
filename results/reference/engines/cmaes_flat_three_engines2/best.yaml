name: cmaes_flat_three_engines2_best
source: study cmaes_flat_three_engines2, evaluation 484 (generation 45)
fitness: 133.14128006659308
genes:
  T: 314.5342325511048
  A: -0.21311566928826153
  B: -0.1998547154991313
  Oc: -0.48950115027478436
  C: 0.49122313331514667
  Oj: 1.6897457335802275
  tj: 0.09017006713338935
  Dp: 0.40429802059512104
  Dn: 0.8527348791398388
  E: 0.32655480356956645
  th: 0.005638378369292273
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.256713047407676
  Eb: 0.12734373875067387
  Ky: 0.3926122475978517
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

name: cmaes_flat_three_engines_gait_start2_best
source: study cmaes_flat_three_engines_gait_start2, evaluation 135 (generation 12)
fitness: 206.29917173692965
genes:
  T: 242.83145010233557
  A: -0.26156188246612455
  B: -0.16143056252914115
  Oc: -0.4383589227343213
  C: 0.283860690263041
  Oj: 1.664801699086419
  tj: 0.11086562743674978
  Dp: 0.5176860459178765
  Dn: 0.650172882082843
  E: 0.22914682010653473
  th: 0.026324401181696058
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.17768657391762344
  Eb: 0.0499961288764252
  Ky: 0.40967084810264076
  Kl: 0
  Kp: -0.20732315215709607
  Pr: -0.0069895658835090885
  Kd: 0.005268354156441631
  Kr: 0
  Oa: 0.027201673539509863
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 4
  engines: [simbody, mujoco, bullet]
  engines_combine: worst
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}, profile: datasheet}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
    start_pose: gait
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: 0.0, upper: 0.5}
    - {name: Kp, lower: -0.5, upper: 0.5}
    - {name: Pr, lower: -0.1, upper: 0.1}
    - {name: Kd, lower: 0.0, upper: 0.025}
    - {name: Oa, lower: -0.1, upper: 0.1}

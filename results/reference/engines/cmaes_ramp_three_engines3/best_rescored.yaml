name: cmaes_ramp_three_engines3_best_rescored
source: "study rescore of results/cmaes_ramp_three_engines3: evaluation 69, validated worst-engine mean score 23.67162566933545 over 6 runs on each of simbody, mujoco, bullet"
fitness: 23.67162566933545
genes:
  T: 253.45556505772083
  A: -0.35106392806957587
  B: -0.21421860903808054
  Oc: -0.5067674190618157
  C: 0.21219708374166846
  Oj: 1.6749088429508106
  tj: 0.083068907140439
  Dp: 0.5135434024541973
  Dn: 0.8998189959200034
  E: 0.19661725976965555
  th: 0.05163167549701783
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.2577300331361327
  Eb: 0.19330583310641103
  Ky: 0.6510895682281426
  Kl: 0
  Kp: 0.11992331593583083
  Pr: -0.011757444342518186
  Kd: 0
  Kr: 0
  Oa: -0.014791525132680838
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 2
  engines: [simbody, mujoco, bullet]
  engines_combine: worst
  terrain: {type: ramp, ramp_angle_deg: 5.0}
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

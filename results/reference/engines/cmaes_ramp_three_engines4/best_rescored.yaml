name: cmaes_ramp_three_engines4_best_rescored
source: "study rescore of results/cmaes_ramp_three_engines4: evaluation 197, validated worst-engine mean score 21.244858173574325 over 6 runs on each of simbody, mujoco, bullet"
fitness: 21.244858173574325
genes:
  T: 333.7707158871534
  A: -0.2603498683602188
  B: -0.15975284717519234
  Oc: -0.5389265718277974
  C: 0.41074979629178787
  Oj: 1.7123454845376107
  tj: 0.08296367843809592
  Dp: 0.3914886706591533
  Dn: 0.842065738914632
  E: 0.31665468930284874
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0.3747731141781375
  Kl: 0
  Kp: -0.02825700218537669
  Pr: 0.0319510718158961
  Kd: 0
  Kr: 0
  Oa: 0.005774950877704993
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
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: Ky, lower: 0.0, upper: 1.0}
    - {name: Kp, lower: -0.5, upper: 0.5}
    - {name: Pr, lower: -0.1, upper: 0.1}
    - {name: Oa, lower: -0.1, upper: 0.1}

name: cmaes_flat_three_engines4_best_rescored
source: "study rescore of results/cmaes_flat_three_engines4: evaluation 38, validated worst-engine mean score 158.0272816102574 over 6 runs on each of simbody, mujoco, bullet"
fitness: 158.0272816102574
genes:
  T: 282.7024520706009
  A: -0.25869387405411326
  B: -0.20108238025577815
  Oc: -0.5
  C: 0.4246290843339047
  Oj: 1.7075918024890133
  tj: 0.10134515681604725
  Dp: 0.4313914170441101
  Dn: 0.820479517641337
  E: 0.3276197196561442
  th: 0.009572141836327824
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.26020176284626084
  Eb: 0.10319086717723258
  Ky: 0.41929831276468627
  Kl: 0
  Kp: -0.00608097025476273
  Pr: 0.02129712067451192
  Kd: 0.00016402173516803675
  Kr: 0
  Oa: -0.010420414161254443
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

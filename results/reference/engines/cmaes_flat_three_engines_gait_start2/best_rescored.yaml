name: cmaes_flat_three_engines_gait_start2_best_rescored
source: "study rescore of results/cmaes_flat_three_engines_gait_start2: evaluation 187, validated worst-engine mean score 198.1791161990467 over 6 runs on each of simbody, mujoco, bullet"
fitness: 198.1791161990467
genes:
  T: 243.06708921106758
  A: -0.24935528757857883
  B: -0.1632479463814625
  Oc: -0.42856148934330607
  C: 0.29509561920288185
  Oj: 1.6290406235154045
  tj: 0.13203571518791257
  Dp: 0.5176369430608531
  Dn: 0.6181179958250614
  E: 0.21254569180111585
  th: 0.03131150048460532
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.15346729195520273
  Eb: 0.04455452253454888
  Ky: 0.3735274516102535
  Kl: 0
  Kp: -0.20834527166822137
  Pr: -0.004451108435779866
  Kd: 0.004133864167091546
  Kr: 0
  Oa: 0.03459807266023854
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

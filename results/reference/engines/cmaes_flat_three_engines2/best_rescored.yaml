name: cmaes_flat_three_engines2_best_rescored
source: "study rescore of results/cmaes_flat_three_engines2: evaluation 466, validated worst-engine mean score 114.2020103832582 over 6 runs on each of simbody, mujoco, bullet"
fitness: 114.2020103832582
genes:
  T: 312.6908063076969
  A: -0.218361131919391
  B: -0.2050887984462562
  Oc: -0.4960749898517744
  C: 0.4675037919952942
  Oj: 1.7067374728846538
  tj: 0.09628303044934618
  Dp: 0.40661559616305754
  Dn: 0.8631864050822955
  E: 0.32248171606901976
  th: 0.015199631852368427
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.2453184599198931
  Eb: 0.14217391070952548
  Ky: 0.40574347744874817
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

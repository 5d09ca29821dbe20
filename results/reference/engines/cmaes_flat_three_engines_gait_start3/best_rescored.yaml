name: cmaes_flat_three_engines_gait_start3_best_rescored
source: "study rescore of results/cmaes_flat_three_engines_gait_start3: evaluation 32, validated worst-engine mean score 200.5687584764255 over 6 runs on each of simbody, mujoco, bullet"
fitness: 200.5687584764255
genes:
  T: 224.92060530315052
  A: -0.2652057821133097
  B: -0.1531916242350294
  Oc: -0.435145554762146
  C: 0.36292802448221473
  Oj: 1.628286484490273
  tj: 0.16361445226624727
  Dp: 0.5385605056969182
  Dn: 0.6016907331233405
  E: 0.20139872449034366
  th: 0.01788739368781549
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.14395959565267785
  Eb: 0.03809058812151639
  Ky: 0.3858157242244892
  Kl: 0
  Kp: -0.16740410339583894
  Pr: -0.007457407074165284
  Kd: 0.003061323793979687
  Kr: 0
  Oa: 0.03366147873584552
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

name: cmaes_flat_three_engines_gait_start_best_rescored
source: "study rescore of results/cmaes_flat_three_engines_gait_start: evaluation 161, validated worst-engine mean score 221.63812040994335 over 6 runs on each of simbody, mujoco, bullet"
fitness: 221.63812040994335
genes:
  T: 221.73232740159858
  A: -0.30445565920793727
  B: -0.1615377257024293
  Oc: -0.42463573614736794
  C: 0.2454544004324532
  Oj: 1.7325846043920796
  tj: 0.11245015333985613
  Dp: 0.528807580388364
  Dn: 0.7565211398859526
  E: 0.19838344426198354
  th: 0.00020560812588638414
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.26007089495058067
  Eb: 0.05290429277562896
  Ky: 0.38236569882974136
  Kl: 0
  Kp: -0.152087706936201
  Pr: -0.01901235471892561
  Kd: 0.005302547787701473
  Kr: 0
  Oa: 0.016572663990475855
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 3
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

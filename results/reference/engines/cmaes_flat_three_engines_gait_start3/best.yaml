name: cmaes_flat_three_engines_gait_start3_best
source: study cmaes_flat_three_engines_gait_start3, evaluation 110 (generation 10)
fitness: 205.5423475133974
genes:
  T: 233.36155797170522
  A: -0.2691050530912472
  B: -0.14999355954320953
  Oc: -0.40945976296318687
  C: 0.4591199799901999
  Oj: 1.5658508124310435
  tj: 0.1298441357761272
  Dp: 0.48954321825527103
  Dn: 0.578596409994876
  E: 0.1983363434560276
  th: 0.0191396470788721
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.17543271138218353
  Eb: 0.043630653413225085
  Ky: 0.38976198320475236
  Kl: 0
  Kp: -0.16413448439389627
  Pr: -0.004652150178105358
  Kd: 0.0028955656610233204
  Kr: 0
  Oa: 0.02380896244354222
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

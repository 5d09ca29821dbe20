name: cmaes_flat_bullet_only_best
source: study cmaes_flat_bullet_only, evaluation 348 (generation 32)
fitness: 131.1740508962546
genes:
  T: 397.9328643152205
  A: -0.5086337067061732
  B: -0.10138520489083491
  Oc: -0.4139731418640682
  C: 0.24208739825401665
  Oj: 1.8128334541825617
  tj: 0.15319527639059752
  Dp: 0.5168328497381149
  Dn: 0.8499664496561427
  E: 0.15555729442022959
  th: 0.09677209795873118
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.21395519269077667
  Eb: 0.037882433939777985
  Ky: 0.22184392300804398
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
  terrain: {type: flat}
  env: {engine: bullet, servo_solve: coupled, integrator: {step: 0.001}, profile: datasheet}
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

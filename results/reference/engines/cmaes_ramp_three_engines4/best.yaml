name: cmaes_ramp_three_engines4_best
source: study cmaes_ramp_three_engines4, evaluation 130 (generation 12)
fitness: 26.054908170484655
genes:
  T: 345.0668277732482
  A: -0.32743621676667667
  B: -0.20557106595171415
  Oc: -0.5170159288139067
  C: 0.5007961159342569
  Oj: 1.6606440347920082
  tj: 0.08807132608364451
  Dp: 0.3728519866290569
  Dn: 0.8281240225112847
  E: 0.3429888500815019
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0.28911807326916367
  Kl: 0
  Kp: 0.0015203855411674017
  Pr: 0.019697865687574548
  Kd: 0
  Kr: 0
  Oa: -0.006921421942456318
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

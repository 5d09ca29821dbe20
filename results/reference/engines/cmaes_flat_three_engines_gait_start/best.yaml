name: cmaes_flat_three_engines_gait_start_best
source: study cmaes_flat_three_engines_gait_start, evaluation 21 (generation 2)
fitness: 206.33049054805198
genes:
  T: 245.54089949480462
  A: -0.30157051936105583
  B: -0.2133986516529144
  Oc: -0.4826398192541891
  C: 0.4347345380222161
  Oj: 1.7036998562404981
  tj: 0.1130169754708302
  Dp: 0.578553818701386
  Dn: 0.9942969178983487
  E: 0.14590234306338856
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.2585919792544359
  Eb: 0.10852093033095554
  Ky: 0.3093129227716132
  Kl: 0
  Kp: -0.1570402447070836
  Pr: -0.011765185299392508
  Kd: 0.0011676598178001253
  Kr: 0
  Oa: -0.0029808135378540934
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

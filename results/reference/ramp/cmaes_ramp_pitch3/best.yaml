name: cmaes_ramp_pitch3_best
source: study cmaes_ramp_pitch3, evaluation 212 (generation 18)
fitness: 238.1759740371907
genes:
  T: 243.60127739340717
  A: -0.2564265520505339
  B: -0.2744059381058074
  Oc: -0.6203812441355584
  C: 0.29310571939625346
  Oj: 1.7258116062473896
  tj: 0.11524835599650647
  Dp: 0.38137757094960556
  Dn: 0.762515676578163
  E: 0.14695598785284059
  th: 0.1240383746448083
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.18750558142918436
  Eb: 0.06762381966180799
  Ky: 0.7776837239886509
  Kl: 0
  Kp: -0.1192372788226761
  Pr: -0.06740318944383522
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 8
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Kp, lower: -2.0, upper: 2.0}
    - {name: Pr, lower: -0.3, upper: 0.3}

name: cmaes_ramp_pitch_best
source: study cmaes_ramp_pitch, evaluation 192 (generation 17)
fitness: 207.23299640202927
genes:
  T: 232.30003864171675
  A: -0.2141501514722428
  B: -0.25807204412652474
  Oc: -0.5478947057665137
  C: 0.2
  Oj: 1.7010981261409186
  tj: 0.09660227457801736
  Dp: 0.4449804784138657
  Dn: 0.6734784189546261
  E: 0.08892736652572428
  th: 0.12097288308303115
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.25182498917229046
  Eb: 0.08831803797325313
  Ky: 0.7481300940535469
  Kl: 0
  Kp: -0.20978406812990613
  Pr: -0.05123919144602723
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 3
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

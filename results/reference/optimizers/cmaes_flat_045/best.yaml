name: cmaes_flat_045_best
source: study cmaes_flat_045, evaluation 1327 (generation 121)
fitness: 1.5426802246919962
genes:
  T: 257.9876390198196
  A: -0.3567245713535666
  B: -0.15483891546536907
  Oc: -0.4738213955224525
  C: 0.4630555492240475
  Oj: 1.6731510105759775
  tj: 0.20527432545448945
  Dp: 0.37406601277491947
  Dn: 0.9317308340940101
  E: 0.15590595498270088
  th: 0.061090237729845204
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.19112883700069722
  Eb: 0.083171084763152
  Ky: 0.2759025745979095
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
  objectives: [cost_of_transport, speed_gap, fall_share]
  objective_weights: [1, 10, 2]
  target_speed: 0.45
  reference_point: [5, 0.5, 1]

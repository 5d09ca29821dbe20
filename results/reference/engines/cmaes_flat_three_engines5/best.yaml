name: cmaes_flat_three_engines5_best
source: study cmaes_flat_three_engines5, evaluation 159 (generation 14)
fitness: 185.51108864715738
genes:
  T: 236.3498370274451
  A: -0.25340578571232875
  B: -0.21455602850954003
  Oc: -0.48841900859350457
  C: 0.6585102752280839
  Oj: 1.6629933290857317
  tj: 0.1049162976482849
  Dp: 0.45294305833400367
  Dn: 0.8294935914118379
  E: 0.284846600274626
  th: 0.030992577598669906
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.2325094859572991
  Eb: 0.12098869438389688
  Ky: 0.4098978392784357
  Kl: 0
  Kp: 0.07948130743302873
  Pr: 0.042450826179327134
  Kd: 0.004245603290097249
  Kr: 0
  Oa: -0.009963427184363854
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

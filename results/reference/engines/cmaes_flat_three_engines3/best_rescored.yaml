name: cmaes_flat_three_engines3_best_rescored
source: "study rescore of results/cmaes_flat_three_engines3: evaluation 158, validated worst-engine mean score 145.2758303022389 over 6 runs on each of simbody, mujoco, bullet"
fitness: 145.2758303022389
genes:
  T: 284.6899069884517
  A: -0.22189240727678872
  B: -0.1842218951451685
  Oc: -0.47823199868907224
  C: 0.4630062395146833
  Oj: 1.696457567594638
  tj: 0.10547451280756823
  Dp: 0.4682128872991705
  Dn: 0.9095844028713987
  E: 0.3189079692742414
  th: 0.005030477539580981
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.23610276356001766
  Eb: 0.10852096806904736
  Ky: 0.39450568048944157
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
  runs: 4
  engines: [simbody, mujoco, bullet]
  engines_combine: worst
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

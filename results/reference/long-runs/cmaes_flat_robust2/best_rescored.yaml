name: cmaes_flat_robust2_best_rescored
source: "study rescore of results/cmaes_flat_robust2: evaluation 999, validated mean score 555.0584349827312 over 10 runs"
fitness: 555.0584349827312
genes:
  T: 227.19420868739707
  A: -0.31904291317253053
  B: -0.10876496223509341
  Oc: -0.4353725438940921
  C: 0.2753165358224338
  Oj: 1.7349408497103247
  tj: 0.09579163730772809
  Dp: 0.4460421512374056
  Dn: 0.946520522296521
  E: 0.1500890899157911
  th: 0.008704028959239923
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.16783510449261968
  Eb: 0.08269024496833739
  Ky: 0.3311313711469651
  Kl: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 5
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 30.0
    fall_drop: 0.15
    start_pose: gait
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05, push_stddev: 1.5}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: 0.0, upper: 0.5}

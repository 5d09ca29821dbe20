name: cmaes_flat_robust2_best
source: study cmaes_flat_robust2, evaluation 830 (generation 76)
fitness: 558.5498834748199
genes:
  T: 227.30688030766822
  A: -0.3217733991164532
  B: -0.10774214796857334
  Oc: -0.42386731295775093
  C: 0.3002946121080662
  Oj: 1.7121884932502074
  tj: 0.10823591675834555
  Dp: 0.43756581904271835
  Dn: 0.919649037967318
  E: 0.1305524264692187
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.1595241704666817
  Eb: 0.07250058360738235
  Ky: 0.32153231428656454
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

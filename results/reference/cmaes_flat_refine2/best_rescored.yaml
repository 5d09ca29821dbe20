name: cmaes_flat_refine2_best_rescored
source: "study rescore of results/cmaes_flat_refine2: evaluation 993, validated mean score 197.29428044379338 over 10 runs"
fitness: 197.29428044379338
genes:
  T: 344.41245917875125
  A: -0.42542665790154544
  B: -0.1434370843741562
  Oc: -0.4909358486781297
  C: 0.22540116406459948
  Oj: 1.7078829354462832
  tj: 0.0023943618279470705
  Dp: 0.42552229525697444
  Dn: 0.6937801672638921
  E: 0.16316973345996824
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the physics of sessions 1-6
  runs: 3
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

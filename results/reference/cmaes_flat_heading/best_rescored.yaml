name: cmaes_flat_heading_best_rescored
source: "study rescore of results/cmaes_flat_heading: evaluation 5, validated mean score 183.32306116901395 over 10 runs"
fitness: 183.32306116901395
genes:
  T: 376.46415360587434
  A: -0.427417853366149
  B: -0.11384312355034626
  Oc: -0.46450287593023704
  C: 0.35321504815602145
  Oj: 1.7243643592541078
  tj: 0.04734160115310541
  Dp: 0.5263838280069231
  Dn: 0.658984773437094
  E: 0.1919740042654472
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: -0.4016412115248231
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
  genome:
    - {name: Ky, lower: -3.0, upper: 3.0}

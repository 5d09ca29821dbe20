name: crs2_flat_best
source: study crs2_flat, evaluation 1808 (generation 165)
fitness: 162.91624979017183
genes:
  T: 235.01120737253257
  A: -0.2044999346384979
  B: -0.0032885351010482873
  Oc: -0.16287578150486998
  C: 0.2
  Oj: 1.4369650401177327
  tj: 0.0037457512395077264
  Dp: 1
  Dn: 1
  E: 0.4976702356427569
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

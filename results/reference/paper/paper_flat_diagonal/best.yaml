name: paper_flat_best
source: study paper_flat, evaluation 2107 (generation 19)
fitness: 182.19979525140073
genes:
  T: 332.25814181197177
  A: -0.3998386808192661
  B: -0.05206124877713775
  Oc: 0.0042039470446544325
  C: 0.3930892960748302
  Oj: 1.4608875474355787
  tj: 0.08742090498139064
  Dp: 0.425471651218986
  Dn: 0.5130041258206701
  E: 0.18325672376727078
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

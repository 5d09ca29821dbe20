name: cmaes_flat_refine_best
source: study cmaes_flat_refine, evaluation 167 (generation 17)
fitness: 212.6425124776848
genes:
  T: 328.1886516129372
  A: -0.41301862007449186
  B: -0.08061105150959352
  Oc: -0.5
  C: 0.46693788062827773
  Oj: 1.725752355839802
  tj: 0.04908374899780634
  Dp: 0.5152719031691706
  Dn: 0.641254595755509
  E: 0.20102699020642426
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

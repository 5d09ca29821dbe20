name: cmaes_flat_refine2_best
source: study cmaes_flat_refine2, evaluation 559 (generation 56)
fitness: 220.50530615193824
genes:
  T: 342.13888746348385
  A: -0.436348403086358
  B: -0.13652544358154994
  Oc: -0.4876670000793528
  C: 0.21914847775616828
  Oj: 1.7261825302121012
  tj: 0.01980043143982174
  Dp: 0.409704182856997
  Dn: 0.6795269169044565
  E: 0.15851436752438058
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

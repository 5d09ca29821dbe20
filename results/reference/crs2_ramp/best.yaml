name: crs2_ramp_best
source: study crs2_ramp, evaluation 1437 (generation 131)
fitness: 75.01221338331673
genes:
  T: 220.988680667578
  A: -0.2
  B: 0
  Oc: -0.2879067573434747
  C: 0.2
  Oj: 1.6061767541257967
  tj: 0.26322077103393615
  Dp: 1
  Dn: 1
  E: 0.5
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
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

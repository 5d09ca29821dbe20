name: paper_ramp_best
source: study paper_ramp, evaluation 61 (generation 1)
fitness: 24.540970404285492
genes:
  T: 360.5940511372509
  A: -0.25984588929677765
  B: -0.18149802756775318
  Oc: -0.05671175685520591
  C: 0.41654165894203565
  Oj: 1.4760669673791191
  tj: 0.1677924676672803
  Dp: 0.29850228458667794
  Dn: 0.1047802342394265
  E: 0.2331691280724213
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
problem:
  type: walking
  runs: 3
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

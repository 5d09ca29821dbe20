name: paper_ramp_best
source: study paper_ramp, evaluation 2013 (generation 18)
fitness: 34.79828801976807
genes:
  T: 424.3589413690295
  A: -0.6951470349916348
  B: -0.10997394190716284
  Oc: -0.30237728381653706
  C: 0.6633153287835294
  Oj: 1.5229868603450476
  tj: 0.061881817486559694
  Dp: 0.8901659069465512
  Dn: 1.0215413271856235
  E: 0.28453789371836086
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
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

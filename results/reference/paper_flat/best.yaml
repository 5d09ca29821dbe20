name: paper_flat_best
source: study paper_flat, evaluation 1066 (generation 10)
fitness: 39.37302300770167
genes:
  T: 592.3164188353047
  A: -0.6676861740560962
  B: -0.06451720653428189
  Oc: 0.07347011773003242
  C: 1.1900140052469241
  Oj: 0
  tj: 0.05234355321769195
  Dp: 0.4748785466984107
  Dn: 0.17041962621850582
  E: 0.09855310619698221
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
problem:
  type: walking
  runs: 3
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

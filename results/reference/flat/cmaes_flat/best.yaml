name: cmaes_flat_best
source: study cmaes_flat, evaluation 1136 (generation 114)
fitness: 248.81487105064966
genes:
  T: 334.03253909292476
  A: -0.4129661288198788
  B: -0.11225368217079207
  Oc: -0.4894128939624597
  C: 0.36544799985947374
  Oj: 1.7040187405448732
  tj: 0.07098972016618817
  Dp: 0.5199127707448282
  Dn: 0.5650021593044976
  E: 0.17531073333256963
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

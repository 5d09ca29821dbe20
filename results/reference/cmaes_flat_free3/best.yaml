name: cmaes_flat_free3_best
source: study cmaes_flat_free3, evaluation 1276 (generation 117)
fitness: 316.49463706348126
genes:
  T: 341.5561582054245
  A: -0.5368593481215915
  B: -0.27517655472086755
  Oc: -0.48947706910090527
  C: 0.21844378439424672
  Oj: 1.509589725867699
  tj: 0.17438676346037033
  Dp: 0.8810091589640806
  Dn: 0.5693809571752169
  E: 0.2110774240244047
  th: 0.06549599773238245
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.3533604882993051
  Eb: 0.06816615230105297
  Ky: 0.18161247682334514
  Kl: 0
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
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: -3.0, upper: 3.0}

name: turbo_flat_best
source: study turbo_flat, evaluation 288 (generation 73)
fitness: 32.466837673636036
genes:
  T: 439.80587292070345
  A: -0.6411597917389338
  B: -0.12167740329921523
  Oc: -0.14698492034200572
  C: 0.8654828760890525
  Oj: 0.4095499512813426
  tj: 0.08347192893769509
  Dp: 0.27734291063351496
  Dn: 0.8508960836294959
  E: 0.21556826801098722
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0
  Kl: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 3
  terrain: {type: flat}
  episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  env:
    servo_solve: coupled
    integrator:
      step: 0.001

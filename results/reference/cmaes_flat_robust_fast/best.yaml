name: cmaes_flat_robust_fast_best
source: study cmaes_flat_robust_fast, evaluation 307 (generation 28)
fitness: 535.9537234338608
genes:
  T: 346.05023073245854
  A: -0.48114207401437914
  B: -0.27355876999416534
  Oc: -0.4840772292549173
  C: 0.3316050227211889
  Oj: 1.5120443712624951
  tj: 0.14575632314539455
  Dp: 0.8961874791374757
  Dn: 0.4773674768105901
  E: 0.28965984404794753
  th: 0.08506041878118242
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.3057370340035934
  Eb: 0.12632521886722037
  Ky: 0.032808365377439905
  Kl: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the physics of sessions 1-6
  runs: 5
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 30.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05, push_stddev: 1.0}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: 0.0, upper: 0.5}

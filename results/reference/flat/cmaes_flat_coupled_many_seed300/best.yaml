name: cmaes_flat_coupled_many_best
source: study cmaes_flat_coupled_many, evaluation 279 (generation 26)
fitness: 309.53681134606495
genes:
  T: 240.54814859874617
  A: -0.35030110759538235
  B: -0.22069145708762883
  Oc: -0.479849948046559
  C: 0.3877313085594705
  Oj: 1.6771505516566299
  tj: 0.127840970217088
  Dp: 0.6082676557145853
  Dn: 0.837498834284196
  E: 0.10689009401894073
  th: 0.015257251424785012
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.29702045825717555
  Eb: 0.07131385972488044
  Ky: 0.27365608789825663
  Kl: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 8
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: 0.0, upper: 0.5}

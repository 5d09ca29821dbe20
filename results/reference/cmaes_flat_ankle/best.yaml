name: cmaes_flat_ankle_best
source: study cmaes_flat_ankle, evaluation 57 (generation 5)
fitness: 317.1057167252925
genes:
  T: 238.6092629402912
  A: -0.39199654571373554
  B: -0.17584533987834608
  Oc: -0.48392105172507366
  C: 0.4033273393618466
  Oj: 1.6177135623649943
  tj: 0.11986939392403895
  Dp: 0.6352887313625303
  Dn: 0.7303432342533775
  E: 0.1230270712245722
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.17727134095638059
  Eb: 0
  Ky: 0.23898658054761376
  Kl: 0
  Oa: -0.007253504095738883
  F: -0.013924297111293837
  Fb: -0.036860403828748
  ta: 0
problem:
  type: walking
  runs: 3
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
    - {name: Oa, lower: -0.3, upper: 0.3}
    - {name: F, lower: -0.5, upper: 0.5}
    - {name: Fb, lower: -0.5, upper: 0.5}
    - {name: ta, lower: 0.0, upper: 0.5}

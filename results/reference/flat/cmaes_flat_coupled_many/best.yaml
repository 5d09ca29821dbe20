name: cmaes_flat_coupled_many_best
source: study cmaes_flat_coupled_many, evaluation 180 (generation 17)
fitness: 324.0240907834643
genes:
  T: 243.7273885737044
  A: -0.39191331134141527
  B: -0.21522671026566356
  Oc: -0.4661947971309505
  C: 0.29924738991677585
  Oj: 1.6637625808380228
  tj: 0.10949707456832088
  Dp: 0.4918834742318405
  Dn: 0.8996869791252484
  E: 0.15534670358837063
  th: 0.027610284493640686
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.31507507055671957
  Eb: 0.07398565209840813
  Ky: 0.29292004512804337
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

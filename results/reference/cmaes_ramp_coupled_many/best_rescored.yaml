name: cmaes_ramp_coupled_many_best_rescored
source: "study rescore of results/cmaes_ramp_coupled_many: evaluation 296, validated mean score 210.84374472805467 over 20 runs"
fitness: 210.84374472805467
genes:
  T: 244.21702883554406
  A: -0.2825111393004782
  B: -0.2845387232336676
  Oc: -0.47789466274919157
  C: 0.32332980266397204
  Oj: 1.686580015522986
  tj: 0.10401123570560197
  Dp: 0.3653020887354481
  Dn: 0.8855187276762129
  E: 0.20997352669239633
  th: 0.004837948378920833
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.28471237320771065
  Eb: 0.13550455504503256
  Ky: 0.6564735283196574
  Kl: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 6
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}

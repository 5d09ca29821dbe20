name: paper_flat_vrep_best
source: study paper_flat_vrep, evaluation 512 (generation 5)
fitness: 72.10902076192268
genes:
  T: 294.1887863105282
  A: -0.548942737165012
  B: -0.19811573315828546
  Oc: -0.28920112610488247
  C: 0.9624083616629425
  Oj: 0.6984722789598489
  tj: 0.13204867506240123
  Dp: 0.5241830839691307
  Dn: 0.5447236844125309
  E: 0.5453240013283266
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0
  Kl: 0
  Kp: 0
  Pr: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 3
  env: {profile: vrep_nao, servo_solve: coupled, integrator: {step: 0.001}}
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

name: crs2_flat_seed1_best
source: study crs2_flat_seed1, evaluation 970 (generation 89)
fitness: 285.06035276936603
genes:
  T: 200
  A: -0.2
  B: -0.4
  Oc: -0.43588964552699005
  C: 0.2
  Oj: 1.7307868215187072
  tj: 0
  Dp: 0.14343197896291854
  Dn: 0
  E: 0.4401020102476193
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
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

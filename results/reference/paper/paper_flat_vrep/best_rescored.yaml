name: paper_flat_vrep_best_rescored
source: "study rescore of results/paper_flat_vrep: evaluation 1968, validated mean score 62.22372669081989 over 10 runs"
fitness: 62.22372669081989
genes:
  T: 177.13895631963965
  A: -0.1710415106252431
  B: -0.03754238873678101
  Oc: -0.21724836434135172
  C: 1.919738366619415
  Oj: 0.48094401071872306
  tj: 0.2237886902366959
  Dp: 0.5872639400445063
  Dn: 0
  E: 0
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

name: paper_ramp_best
source: study paper_ramp, evaluation 1345 (generation 12)
fitness: 41.777523127412366
genes:
  T: 146.9834469646185
  A: -0.24386411491169563
  B: 0.021676738348079982
  Oc: -0.33590386854494514
  C: 0.3226060871195511
  Oj: 1.6587321500670897
  tj: 0.28712521456204504
  Dp: 0.37159189600507636
  Dn: 0.14831767901574072
  E: -0.06303841405116987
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
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  env:
    servo_solve: coupled
    integrator:
      step: 0.001

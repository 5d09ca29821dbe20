name: paper_flat_best
source: study paper_flat, evaluation 1168 (generation 10)
fitness: 239.72084890906422
genes:
  T: 200
  A: -0.3838297179207788
  B: -0.3901460409308012
  Oc: -0.31987032641408564
  C: 2.8239451848539763
  Oj: 0.5276088128890732
  tj: 0.24150012310896593
  Dp: 0.12066457378104248
  Dn: 1.2715521081990981
  E: -0.014315989183545041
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
  Kd: 0
  Kr: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 3
  env: {engine: bullet, profile: vrep_nao, servo_solve: coupled, integrator: {step: 0.001}}
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

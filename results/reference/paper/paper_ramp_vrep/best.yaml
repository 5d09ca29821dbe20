name: paper_ramp_vrep_best
source: study paper_ramp_vrep, evaluation 975 (generation 9)
fitness: 40.69505934684232
genes:
  T: 468.2122455985055
  A: -0.7084871094858621
  B: -0.17495494040981735
  Oc: -0.187198955337672
  C: 1.6458951165857862
  Oj: 0.6317792184115723
  tj: 0.1252811175695
  Dp: 0.13382988434666276
  Dn: 0.07302115838559467
  E: 0.24400752696741368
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
  terrain: {type: ramp, ramp_angle_deg: 5.0, ramp_start_x: 0.694}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

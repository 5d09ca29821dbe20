name: cmaes_ramp_pitch2_best
source: study cmaes_ramp_pitch2, evaluation 528 (generation 45)
fitness: 236.9267313702588
genes:
  T: 240.1559110967035
  A: -0.3092149980912118
  B: -0.24984607395099948
  Oc: -0.5873151722895287
  C: 0.30622405949253234
  Oj: 1.6998396311629642
  tj: 0.13942070056381833
  Dp: 0.39094243846061094
  Dn: 0.7772447576255442
  E: 0.15165930593483654
  th: 0.11647083306484401
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.2004097052700627
  Eb: 0.09456601381279614
  Ky: 0.7358209358454681
  Kl: 0
  Kp: -0.14398625694164613
  Pr: -0.060647759831927384
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 5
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
    - {name: Kp, lower: -2.0, upper: 2.0}
    - {name: Pr, lower: -0.3, upper: 0.3}

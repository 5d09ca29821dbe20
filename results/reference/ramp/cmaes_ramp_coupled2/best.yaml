name: cmaes_ramp_coupled2_best
source: study cmaes_ramp_coupled2, evaluation 525 (generation 48)
fitness: 188.99694677713808
genes:
  T: 280.11008990298825
  A: -0.30670615037063864
  B: -0.24941856774667037
  Oc: -0.5082136840746743
  C: 0.3291185498075891
  Oj: 1.690502455378998
  tj: 0.07541466901584667
  Dp: 0.33284971938335894
  Dn: 0.9683364945858711
  E: 0.25161859608084497
  th: 0.013417352438473983
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.31846149678062124
  Eb: 0.16571917039335915
  Ky: 0.7865877965952026
  Kl: 0
problem:
  type: walking
  runs: 3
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

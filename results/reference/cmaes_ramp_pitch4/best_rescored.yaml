name: cmaes_ramp_pitch4_best_rescored
source: "study rescore of results/cmaes_ramp_pitch4: evaluation 0, validated mean score 486.0991153789631 over 10 runs"
fitness: 486.0991153789631
genes:
  T: 236.25985737983757
  A: -0.28830399246283567
  B: -0.2819714047555406
  Oc: -0.6299983709897461
  C: 0.3126634565726195
  Oj: 1.7364523289040674
  tj: 0.0884628771991625
  Dp: 0.3995559139676632
  Dn: 0.7718123104179271
  E: 0.17409716593019672
  th: 0.11423006989464324
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.19579952522881525
  Eb: 0.06445119369854803
  Ky: 0.7307413941983718
  Kl: 0.049378847529083725
  Kp: -0.18530574993592586
  Pr: -0.06261021749653517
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
    time_limit: 30.0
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
    - {name: Kl, lower: -1.0, upper: 1.0}

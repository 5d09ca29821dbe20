name: cmaes_ramp_coupled_best_rescored
source: "study rescore of results/cmaes_ramp_coupled: evaluation 587, validated mean score 115.31234777078339 over 10 runs"
fitness: 115.31234777078339
genes:
  T: 283.5729014018992
  A: -0.4287741927978348
  B: -0.22065251494709248
  Oc: -0.47608983445046626
  C: 0.4293396270520988
  Oj: 1.6144205283673065
  tj: 0.09349504006903624
  Dp: 0.3650997210807732
  Dn: 0.936633862751808
  E: 0.16416320122573036
  th: 0.027893510660476385
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.24879706088933567
  Eb: 0.09068723196020592
  Ky: 0.3977381725768563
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

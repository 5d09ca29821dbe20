name: cmaes_ramp_pitch_best_rescored
source: "study rescore of results/cmaes_ramp_pitch: evaluation 200, validated mean score 188.98103718850626 over 10 runs"
fitness: 188.98103718850626
genes:
  T: 229.53008155841587
  A: -0.2830284356343127
  B: -0.24444592666944767
  Oc: -0.6240292852711636
  C: 0.2
  Oj: 1.771349244886195
  tj: 0.11918552812155384
  Dp: 0.3505468845274578
  Dn: 0.7905731204881031
  E: 0.15223550618592988
  th: 0.06995456353010188
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.19055671880932418
  Eb: 0.10136188535981411
  Ky: 0.9408419443121425
  Kl: 0
  Kp: -0.06665026282724651
  Pr: -0.07746312783304415
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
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
    - {name: Kp, lower: -2.0, upper: 2.0}
    - {name: Pr, lower: -0.3, upper: 0.3}

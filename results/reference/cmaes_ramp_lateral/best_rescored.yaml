name: cmaes_ramp_lateral_best_rescored
source: "study rescore of results/cmaes_ramp_lateral: evaluation 1162, validated mean score 114.89416350234413 over 10 runs"
fitness: 114.89416350234413
genes:
  T: 296.8338037923731
  A: -0.4592780489842395
  B: -0.05473452091560482
  Oc: -0.24292260171863506
  C: 0.3625603170489097
  Oj: 1.5740548628676507
  tj: 0.008501448746031893
  Dp: 0.05380049529469409
  Dn: 0.21642059778071734
  E: 0.08112428284547422
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0.47760204068355616
  Kl: 0.01967046709300435
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the physics of sessions 1-6
  runs: 3
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Kl, lower: -2.0, upper: 2.0}

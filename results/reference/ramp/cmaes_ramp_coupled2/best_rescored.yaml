name: cmaes_ramp_coupled2_best_rescored
source: "study rescore of results/cmaes_ramp_coupled2: evaluation 595, validated mean score 161.00313689872578 over 10 runs"
fitness: 161.00313689872578
genes:
  T: 275.73243659486127
  A: -0.31067059419683907
  B: -0.23924390854305122
  Oc: -0.5049689305191986
  C: 0.4619959389155407
  Oj: 1.7075444963974604
  tj: 0.08690781351223047
  Dp: 0.29442359813284424
  Dn: 0.9548837093426483
  E: 0.25747278848398786
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.3278736671158656
  Eb: 0.18801772879812886
  Ky: 0.8340420014550869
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

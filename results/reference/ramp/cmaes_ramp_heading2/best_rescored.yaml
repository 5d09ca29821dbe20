name: cmaes_ramp_heading2_best_rescored
source: "study rescore of results/cmaes_ramp_heading2: evaluation 1433, validated mean score 127.17257498364486 over 10 runs"
fitness: 127.17257498364486
genes:
  T: 293.5311538707053
  A: -0.46153673383350446
  B: -0.09517353017104613
  Oc: -0.25805803303540475
  C: 0.36854376761032426
  Oj: 1.5671703475711993
  tj: 0.0022388171714529436
  Dp: 0.10730266836805998
  Dn: 0.27383254729035483
  E: 0.12125738014168709
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0.4619594963272764
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Ky, lower: -3.0, upper: 3.0}

name: cmaes_ramp_heading_best_rescored
source: "study rescore of results/cmaes_ramp_heading: evaluation 1273, validated mean score 107.79508536312524 over 10 runs"
fitness: 107.79508536312524
genes:
  T: 274.47499039204877
  A: -0.40778123339564853
  B: -0.06206612775927184
  Oc: -0.275713526065847
  C: 0.3234609500902579
  Oj: 1.5723390536961097
  tj: 0.017299992676209405
  Dp: 0.05542578646641664
  Dn: 0.23624041734052073
  E: 0.15227780637108757
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0.6488064602660533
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

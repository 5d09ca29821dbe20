name: crs2_flat_best_rescored
source: "study rescore of results/crs2_flat: evaluation 1764, validated mean score 139.0034774606368 over 10 runs"
fitness: 139.0034774606368
genes:
  T: 233.06163274667378
  A: -0.20322997079346253
  B: -0.005429326973687051
  Oc: -0.07393275015655473
  C: 0.2
  Oj: 1.4065698177683585
  tj: 0.005204026578545325
  Dp: 1
  Dn: 1
  E: 0.5
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the physics of sessions 1-6
  runs: 3
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

name: cmaes_flat_wide_best_rescored
source: "study rescore of results/cmaes_flat_wide: evaluation 2178, validated mean score 161.96967159820832 over 10 runs"
fitness: 161.96967159820832
genes:
  T: 477.78144761986704
  A: -0.5428977216273019
  B: -0.23252278133209126
  Oc: -0.8909282444557431
  C: 0.09263013319813646
  Oj: 1.8942731350625377
  tj: 0.23450355452936658
  Dp: 0.5508115603323467
  Dn: 1.3358141795836258
  E: 0.15966234928189843
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0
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
  genome:
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: C, lower: 0.0, upper: 3.1}
    - {name: Dp, lower: 0.0, upper: 1.5}
    - {name: Dn, lower: 0.0, upper: 1.5}

name: cmaes_ramp_refine_best_rescored
source: "study rescore of results/cmaes_ramp_refine: evaluation 1407, validated mean score 102.08505763051392 over 10 runs"
fitness: 102.08505763051392
genes:
  T: 297.6317313650859
  A: -0.34949785123890553
  B: -0.06889282194507707
  Oc: -0.1324968123960723
  C: 0.34276521541190474
  Oj: 1.5115149894034274
  tj: 0.10951371569588944
  Dp: 0.15889112176546905
  Dn: 0.4665541448584479
  E: 0.09281149394381913
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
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

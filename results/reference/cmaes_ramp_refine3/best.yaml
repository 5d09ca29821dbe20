name: cmaes_ramp_refine3_best
source: study cmaes_ramp_refine3, evaluation 1450 (generation 146)
fitness: 120.13093880490118
genes:
  T: 244.25210758880553
  A: -0.2828886308432943
  B: -0.1635458992943487
  Oc: -0.011031743190182741
  C: 0.324003517392595
  Oj: 1.4233608601818284
  tj: 0.11487120770526361
  Dp: 0.05096152656847745
  Dn: 0.38315568011583023
  E: 0.13052397572720367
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
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

name: cmaes_ramp_refine_best
source: study cmaes_ramp_refine, evaluation 1410 (generation 142)
fitness: 121.79930340848914
genes:
  T: 296.73165824008487
  A: -0.36741133111691515
  B: -0.06662709306808307
  Oc: -0.12368188614003994
  C: 0.3518910647165958
  Oj: 1.5010149330038183
  tj: 0.11489488801113831
  Dp: 0.15916998311687125
  Dn: 0.4459192176843752
  E: 0.08920484713633374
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

name: cmaes_ramp_refine2_best
source: study cmaes_ramp_refine2, evaluation 728 (generation 73)
fitness: 107.32013210356887
genes:
  T: 287.8619569984799
  A: -0.3525493178736472
  B: -0.09362870214089714
  Oc: -0.050785137152914106
  C: 0.38814414846837964
  Oj: 1.4838513980794987
  tj: 0.08605852682075038
  Dp: 0.04889638239137866
  Dn: 0.552837027413749
  E: 0.10647468700937596
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the physics of sessions 1-6
  runs: 6
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

name: cmaes_ramp_gait_start_best
source: study cmaes_ramp_gait_start, evaluation 1367 (generation 125)
fitness: 290.37028314942717
genes:
  T: 249.56808123091292
  A: -0.4477240427553709
  B: -0.2581413338049461
  Oc: -0.23016812698533673
  C: 0.27194774357608315
  Oj: 1.4877083254014325
  tj: 0.1291266349906926
  Dp: 0.05193234867687591
  Dn: 0.1395294466455597
  E: 0.08634095999958827
  th: 0.13787518258595494
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.10776074327661989
  Eb: 0.23883481125325093
  Ky: 0.5811520171826632
  Kl: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the physics of sessions 1-6
  runs: 3
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
    start_pose: gait
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}

name: cmaes_ramp_heading3_best_rescored
source: "study rescore of results/cmaes_ramp_heading3: evaluation 1193, validated mean score 120.56621372426589 over 10 runs"
fitness: 120.56621372426589
genes:
  T: 267.3811602082506
  A: -0.4093069151724321
  B: -0.06984025241342395
  Oc: -0.18055379070642769
  C: 0.34343765539039406
  Oj: 1.5349722750682673
  tj: 0.008470134116247585
  Dp: 0.01572153534989271
  Dn: 0.24261852563602512
  E: 0.1579439305142056
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0.6365480372297392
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
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Ky, lower: -3.0, upper: 3.0}

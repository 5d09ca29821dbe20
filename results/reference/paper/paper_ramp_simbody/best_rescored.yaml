name: paper_ramp_simbody_best_rescored
source: "study rescore of results/paper_ramp_simbody: evaluation 1936, validated mean score 76.52869059291743 over 10 runs"
fitness: 76.52869059291743
genes:
  T: 81.13020517316016
  A: -0.224308677201689
  B: -0.035534679831338734
  Oc: -0.40607089407549013
  C: 0.8988935103690594
  Oj: 1.0906715384469465
  tj: 0.06100471115607997
  Dp: 1.045318409647952
  Dn: 0.007982054544466599
  E: 0.004060670536828598
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0
  Kl: 0
  Kp: 0
  Pr: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 3
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  env:
    profile: datasheet
    servo_solve: coupled
    integrator:
      step: 0.001

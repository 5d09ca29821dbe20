name: cmaes_ramp_free3_best_rescored
source: "study rescore of results/cmaes_ramp_free3: evaluation 1051, validated mean score 218.04498644490454 over 10 runs"
fitness: 218.04498644490454
genes:
  T: 245.55685364007874
  A: -0.44140233229850845
  B: -0.19999412871599903
  Oc: -0.1937359257548179
  C: 0.33049305142006435
  Oj: 1.459947263934786
  tj: 0.15120599847642538
  Dp: 0.0660999703079599
  Dn: 0.18266699454488305
  E: 0.05215802306823961
  th: 0.15197295504028402
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.0589661375415925
  Eb: 0.25244142962847305
  Ky: 0.755691999154839
  Kl: 0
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
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}

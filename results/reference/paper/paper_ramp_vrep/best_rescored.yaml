name: paper_ramp_vrep_best_rescored
source: "study rescore of results/paper_ramp_vrep: evaluation 1364, validated mean score 28.63019050080434 over 10 runs"
fitness: 28.63019050080434
genes:
  T: 439.3457645707451
  A: -0.5094117417229871
  B: -0.17450788399232217
  Oc: -0.20569170910369808
  C: 2.3407561904766654
  Oj: 0.3795797612396325
  tj: 0.2051220942903731
  Dp: 0.5184332196081138
  Dn: 0.6194190566540557
  E: -0.06117111331386539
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
  env: {profile: vrep_nao, servo_solve: coupled, integrator: {step: 0.001}}
  terrain: {type: ramp, ramp_angle_deg: 5.0, ramp_start_x: 0.694}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

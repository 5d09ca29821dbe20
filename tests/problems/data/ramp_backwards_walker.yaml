# A ramp gait that walks backwards: the paper GA's rescored pick on the ramp when a ramp run
# stopped for going back only once past the ramp's start (episode.ramp_backwards_rule on_ramp).
name: ramp_backwards_walker
source: "study rescore of results/paper_ramp: evaluation 1968, validated mean score 40.77161969329167 over 10 runs"
fitness: 40.77161969329167
genes:
  T: 499.7360762239517
  A: 0.4152068651405252
  B: 0.05815890762634909
  Oc: -0.6108905132502992
  C: 0.05965622596781689
  Oj: 1.6785858557722593
  tj: 0.26777984816081796
  Dp: 0.40921918032960336
  Dn: 0.3996072434883465
  E: 0
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0
  Kl: 0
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
    servo_solve: coupled
    integrator:
      step: 0.001

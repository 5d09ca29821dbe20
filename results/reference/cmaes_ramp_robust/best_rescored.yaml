name: cmaes_ramp_robust_best_rescored
source: "study rescore of results/cmaes_ramp_robust: evaluation 15, validated mean score 434.5190913047415 over 10 runs"
fitness: 434.5190913047415
genes:
  T: 230.91274415685638
  A: -0.38647418362795993
  B: -0.21525587501268642
  Oc: -0.18067318073590055
  C: 0.2772523044107283
  Oj: 1.5114044154775494
  tj: 0.12717177782110872
  Dp: 0.06238514442146285
  Dn: 0.2210461780795242
  E: 0.060276996515645234
  th: 0.1297035756347274
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.09333394308609329
  Eb: 0.23398666317541056
  Ky: 0.9932742239172789
  Kl: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the physics of sessions 1-6
  runs: 5
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 30.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05, push_stddev: 1.0}
  genome:
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}

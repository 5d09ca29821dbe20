name: cmaes_ramp_refine3_best_rescored
source: "study rescore of results/cmaes_ramp_refine3: evaluation 1323, validated mean score 77.04384810428675 over 10 runs"
fitness: 77.04384810428675
genes:
  T: 245.1041684339989
  A: -0.2768230818924845
  B: -0.1579962783387838
  Oc: -0.006053257147872082
  C: 0.3290721689750918
  Oj: 1.4242662442674858
  tj: 0.11791892787519147
  Dp: 0.060770658747431205
  Dn: 0.3859430875865258
  E: 0.13568629683612965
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

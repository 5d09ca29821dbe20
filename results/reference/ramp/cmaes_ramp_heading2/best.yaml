name: cmaes_ramp_heading2_best
source: study cmaes_ramp_heading2, evaluation 1409 (generation 129)
fitness: 161.94870820403173
genes:
  T: 295.5855904666202
  A: -0.4560143906758891
  B: -0.09852282288922509
  Oc: -0.26494789088819465
  C: 0.3751187800739566
  Oj: 1.5665648867659059
  tj: 0.0025223910478890683
  Dp: 0.11325304981053423
  Dn: 0.2912055166106209
  E: 0.11781545306952372
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0.5078684071490782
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

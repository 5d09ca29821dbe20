name: cmaes_ramp_gait_start_best_rescored
source: "study rescore of results/cmaes_ramp_gait_start: evaluation 1254, validated mean score 235.36102973020178 over 10 runs"
fitness: 235.36102973020178
genes:
  T: 247.97499894406397
  A: -0.43653985682892116
  B: -0.2585944573527517
  Oc: -0.22959090465291937
  C: 0.3009963040011255
  Oj: 1.4765057939707444
  tj: 0.12681426493517403
  Dp: 0.04097544443201119
  Dn: 0.14077403835417138
  E: 0.0888590191694071
  th: 0.14019912804138634
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.10823977917513396
  Eb: 0.2461640757874487
  Ky: 0.5120726174210799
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

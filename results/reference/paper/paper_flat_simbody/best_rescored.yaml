name: paper_flat_simbody_best_rescored
source: "study rescore of results/paper_flat_simbody: evaluation 2291, validated mean score 105.40709709762454 over 10 runs"
fitness: 105.40709709762454
genes:
  T: 284.9457113111403
  A: -0.3883998543595413
  B: -0.10216436623579472
  Oc: -0.38712414855423766
  C: 3.1
  Oj: 1.7032972651367717
  tj: 0.08830550400506634
  Dp: 0.8167360500315516
  Dn: 0.5254912699004418
  E: 0.4711497572340123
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
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  env:
    servo_solve: coupled
    integrator:
      step: 0.001

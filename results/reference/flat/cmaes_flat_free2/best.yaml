name: cmaes_flat_free2_best
source: study cmaes_flat_free2, evaluation 1087 (generation 99)
fitness: 318.45458873614234
genes:
  T: 338.95186561660046
  A: -0.5440377197310797
  B: -0.27892609815131686
  Oc: -0.47761807215154506
  C: 0.2
  Oj: 1.4970699671864698
  tj: 0.1497254313833233
  Dp: 0.9309195962535064
  Dn: 0.5194396734455929
  E: 0.21901991884303137
  th: 0.06973485318166524
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.3995978359327842
  Eb: 0.09973208730734279
  Ky: 0
  Kl: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}

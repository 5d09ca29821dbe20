name: cmaes_flat_robust_best
source: study cmaes_flat_robust, evaluation 226 (generation 21)
fitness: 540.4565180080051
genes:
  T: 235.6067732533132
  A: -0.40977369216951165
  B: -0.11943412418283267
  Oc: -0.49648871189660665
  C: 0.6438810798899824
  Oj: 1.6482074155338478
  tj: 0.09097629194894692
  Dp: 0.5812616927186531
  Dn: 0.8053534325155381
  E: 0.19507524709138666
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.18671617023820616
  Eb: 0.14529365024015162
  Ky: 0.13051422289033854
  Kl: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 5
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 30.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05, push_stddev: 1.5}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: 0.0, upper: 0.5}

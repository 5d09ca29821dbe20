name: cmaes_flat_robust_fast_best_rescored
source: "study rescore of results/cmaes_flat_robust_fast: evaluation 896, validated mean score 437.75434685077863 over 10 runs"
fitness: 437.75434685077863
genes:
  T: 349.1815029201538
  A: -0.528411809209929
  B: -0.24887724711521605
  Oc: -0.4807793405354064
  C: 0.38354932571260303
  Oj: 1.5990912161976514
  tj: 0.1424935963523738
  Dp: 0.8515526561976174
  Dn: 0.4657183778235476
  E: 0.29949021817286803
  th: 0.07046843785884298
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.28827984193934547
  Eb: 0.12339349413808455
  Ky: 0.028106261636324122
  Kl: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the physics of sessions 1-6
  runs: 5
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 30.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05, push_stddev: 1.0}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: 0.0, upper: 0.5}

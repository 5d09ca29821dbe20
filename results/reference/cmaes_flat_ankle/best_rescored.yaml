name: cmaes_flat_ankle_best_rescored
source: "study rescore of results/cmaes_flat_ankle: evaluation 381, validated mean score 306.1818835888704 over 10 runs"
fitness: 306.1818835888704
genes:
  T: 249.03516821366256
  A: -0.3892282421352343
  B: -0.19695590180007538
  Oc: -0.4021067556325774
  C: 0.27945134357744283
  Oj: 1.6137842597538075
  tj: 0.10088759838329424
  Dp: 0.7524879770991234
  Dn: 0.8728267043504185
  E: 0.12328412976542916
  th: 0.04533368399574117
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.2550947025525277
  Eb: 0.11468329138867449
  Ky: 0.2754497146522302
  Kl: 0
  Oa: 0.06084510249807901
  F: 0.0039968661189011545
  Fb: -0.0025805352493642464
  ta: 0.03915836413327729
problem:
  type: walking
  runs: 3
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: 0.0, upper: 0.5}
    - {name: Oa, lower: -0.3, upper: 0.3}
    - {name: F, lower: -0.5, upper: 0.5}
    - {name: Fb, lower: -0.5, upper: 0.5}
    - {name: ta, lower: 0.0, upper: 0.5}

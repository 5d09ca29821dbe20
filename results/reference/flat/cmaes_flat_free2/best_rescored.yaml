name: cmaes_flat_free2_best_rescored
source: "study rescore of results/cmaes_flat_free2: evaluation 1082, validated mean score 311.75145474740043 over 10 runs"
fitness: 311.75145474740043
genes:
  T: 339.4278369673972
  A: -0.5456750453159173
  B: -0.2792491701032146
  Oc: -0.47608394646578855
  C: 0.2017608153103359
  Oj: 1.498077124428111
  tj: 0.14866492644241533
  Dp: 0.9309999379158455
  Dn: 0.5122689438668694
  E: 0.22185987664035026
  th: 0.06968106145009326
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.4026646447050655
  Eb: 0.10021815374915091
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

name: cmaes_flat_free3_best_rescored
source: "study rescore of results/cmaes_flat_free3: evaluation 1444, validated mean score 252.8560926801656 over 10 runs"
fitness: 252.8560926801656
genes:
  T: 340.74674835277324
  A: -0.535072534516968
  B: -0.2786526040561129
  Oc: -0.4825594087533689
  C: 0.2218960489186414
  Oj: 1.5145985260707306
  tj: 0.17632533128958633
  Dp: 0.8819731175573942
  Dn: 0.5584026819386676
  E: 0.22120312689082497
  th: 0.06453242396392717
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.3665081600780223
  Eb: 0.06487807530624476
  Ky: 0.06217522615960558
  Kl: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the physics of sessions 1-6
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
    - {name: Ky, lower: -3.0, upper: 3.0}

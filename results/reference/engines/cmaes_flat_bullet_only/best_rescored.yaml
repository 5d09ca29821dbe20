name: cmaes_flat_bullet_only_best_rescored
source: "study rescore of results/cmaes_flat_bullet_only: evaluation 13, validated mean score 185.033916819385 over 6 runs"
fitness: 185.033916819385
genes:
  T: 265.57018232014076
  A: -0.38036966686519247
  B: -0.1480160767056134
  Oc: -0.5
  C: 0.2
  Oj: 1.8054203858596996
  tj: 0.09145912567068865
  Dp: 0.42452812773435894
  Dn: 0.9801360476285482
  E: 0.18043211754288993
  th: 0.024172803296609778
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.2874074033070471
  Eb: 0.07179887093995287
  Ky: 0.23838073350243727
  Kl: 0
  Kp: 0
  Pr: 0
  Kd: 0
  Kr: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 2
  terrain: {type: flat}
  env: {engine: bullet, servo_solve: coupled, integrator: {step: 0.001}, profile: datasheet}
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

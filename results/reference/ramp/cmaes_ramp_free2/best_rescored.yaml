name: cmaes_ramp_free2_best_rescored
source: "study rescore of results/cmaes_ramp_free2: evaluation 1475, validated mean score 127.59422293210227 over 10 runs"
fitness: 127.59422293210227
genes:
  T: 242.309871725419
  A: -0.398368152819782
  B: -0.1971250421156297
  Oc: -0.20360534147276987
  C: 0.2663582082332984
  Oj: 1.4655686487692097
  tj: 0.11906861125015639
  Dp: 0.14158278235340158
  Dn: 0.20210898549152037
  E: 0.07242977091955573
  th: 0.13350022323680547
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.15228862057955164
  Eb: 0.14878108496523748
  Ky: 0.7157374805460295
  Kl: 0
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
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}

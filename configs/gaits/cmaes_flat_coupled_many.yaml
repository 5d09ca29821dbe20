# The flat gait under the servo fidelity fix (env.servo_solve: coupled, 1 ms steps): the rescore
# pick of configs/cmaes_flat_coupled_many.yaml (results/reference/flat/cmaes_flat_coupled_many/
# best_rescored.yaml), 0/20 falls at 0.667 m/s on unseen 15 s runs; long test 50/50 to 200 m
# at 0.70 m/s over seeds 4242, 9191, 1, 2, 3 (docs/results/long-runs.md):
#   bin/study replay THIS --runs 10 --seed 1 --no-time-limit --max-distance 200
name: cmaes_flat_coupled_many
source: "study rescore of results/cmaes_flat_coupled_many: evaluation 167, validated mean score 316.1461794654409 over 20 runs"
fitness: 316.1461794654409
genes:
  T: 246.08825767430017
  A: -0.38778341554845164
  B: -0.20871335688583353
  Oc: -0.46039795861934796
  C: 0.3360197338485108
  Oj: 1.6854317073081422
  tj: 0.11372736176081619
  Dp: 0.48272102814167994
  Dn: 0.9088275967146707
  E: 0.16232041328136598
  th: 0.017763626090634577
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.31930097508952304
  Eb: 0.07467089671399953
  Ky: 0.28407471344495916
  Kl: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 8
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

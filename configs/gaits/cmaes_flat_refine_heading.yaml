# The robust flat gait of configs/experiments/flat/cmaes_flat_refine.yaml (results/reference/flat/cmaes_flat_refine,
# evaluation 167) with the heading loop on: Ky = 0.1, every other gene unchanged. Without the
# loop its long runs wander in circles (0-1 of 10 get 200 m from the start); with it they walk
# straight. Ky was picked among 0, 0.1, 0.15, 0.2, 0.3 by the long test (10 runs, no time limit,
# 200 m cap) under replay seed 4242 (most runs reaching 200 m, then past 50 m) and validated
# under seed 9191 (docs/results/). Replay: bin/study replay THIS --runs 10 --seed 9191
#   --no-time-limit --max-distance 200
name: cmaes_flat_refine_heading
source: "cmaes_flat_refine evaluation 167 with the heading loop Ky = 0.1 (picked on long runs, replay seed 4242)"
genes:
  T: 328.1886516129372
  A: -0.41301862007449186
  B: -0.08061105150959352
  Oc: -0.5
  C: 0.46693788062827773
  Oj: 1.725752355839802
  tj: 0.04908374899780634
  Dp: 0.5152719031691706
  Dn: 0.641254595755509
  E: 0.20102699020642426
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0.1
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

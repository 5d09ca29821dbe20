# The robustness-trained flat gait (cmaes_flat_robust.yaml, same genes) with
# `episode.start_pose: gait`: each run settles in the gait's neutral pose (its crouch) instead
# of the straight-legged initial pose, so it does not start with the drop into the crouch.
# Long test: bin/study replay THIS --runs 10 --seed 4242 --no-time-limit --max-distance 200
name: cmaes_flat_robust_gait_start
source: 'study rescore of results/cmaes_flat_robust: evaluation 987, validated mean
  score 478.7175171245153 over 10 runs'
genes:
  T: 236.08873727287806
  A: -0.3648975928743081
  B: -0.1146544384710399
  Oc: -0.47268177100359693
  C: 0.43751561548272716
  Oj: 1.6457636244692837
  tj: 0.12524149859739264
  Dp: 0.704924061980635
  Dn: 0.8245040478972964
  E: 0.21214767432714393
  th: 0.021465918322257554
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.1583583394234485
  Eb: 0.11031463765229474
  Ky: 0.2377804663659948
  Kl: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3
  terrain:
    type: flat
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
    start_pose: gait
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.005
    friction_rel_stddev: 0.05
  genome:
  - name: Cb
    lower: 0.0
    upper: 1.0
  - name: Eb
    lower: 0.0
    upper: 0.5
  - name: th
    lower: 0.0
    upper: 0.5
  - name: Ky
    lower: 0.0
    upper: 0.5

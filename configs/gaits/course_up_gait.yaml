# The up gait of the gait library tuned on the hill course (the rescore pick of
# configs/experiments/course/cmaes_library_hill_reliable.yaml): the ramp record retuned to take
# over from and hand back to course_flat_gait.yaml; docs/results/courses.md.
#   bin/study replay THIS --runs 20 --seed 7
name: course_up_gait
source: "study rescore of results/cmaes_library_hill_reliable: evaluation 134, validated mean score 118.38974380712098 over 20 runs, its up gait"
genes:
  T: 231.77101421357338
  A: -0.32086575968023023
  B: -0.22995070885687838
  Oc: -0.5701887125950125
  C: 0.2198965340676088
  Oj: 1.7082589198828333
  tj: 0.09941331346316215
  Dp: 0.41476952969444986
  Dn: 0.7740659396707245
  E: 0.16911409571414507
  th: 0.1207747599329117
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.23268645725827178
  Eb: 0.0725379275390496
  Ky: 1.0953911654465749
  Kl: 0
  Kp: -0.22250476660737295
  Pr: -0.11451507041771047
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 8
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Kp, lower: -2.0, upper: 2.0}
    - {name: Pr, lower: -0.3, upper: 0.3}

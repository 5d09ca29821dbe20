# The down gait of the gait library tuned on the hill course (the rescore pick of
# configs/experiments/course/cmaes_library_hill_down40.yaml): course_flat_gait with its period,
# amplitudes, posture and loops retuned for 5-degree descents; docs/results/courses.md.
#   bin/study replay THIS --runs 20 --seed 7
name: course_down_gait
source: "study rescore of results/cmaes_library_hill_down40: evaluation 41, validated mean score 127.99212226097254 over 40 runs, its down gait"
genes:
  T: 245.83304456532255
  A: -0.32376597202449475
  B: -0.2203721882669068
  Oc: -0.3952968255390984
  C: 0.18604774372078672
  Oj: 1.6847181835468814
  tj: 0.09608723852254375
  Dp: 0.5651101724746934
  Dn: 0.8687578844189967
  E: 0.20275613939016884
  th: 0.017763626090634577
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.34015180048122645
  Eb: 0.08605435351636712
  Ky: -0.08820890090203637
  Kl: 0.07698884330725164
  Kp: 0.27543459021765937
  Pr: -0.022564053322517597
  Oa: 0.08856359219344506
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 8
  terrain:
    type: course
    segments: [{length: 1}, {length: 2, angle_deg: -2}, {length: 2, angle_deg: -3.5},
               {length: 3, angle_deg: -5}, {length: 2}]
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 25.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: T, lower: 200, upper: 600}
    - {name: A, lower: -1.0, upper: -0.2}
    - {name: B, lower: -0.4, upper: 0.0}
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: C, lower: 0.2, upper: 3.1}
    - {name: Oj, lower: 0.0, upper: 2.0}
    - {name: E, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: Kp, lower: -2.0, upper: 2.0}
    - {name: Pr, lower: -0.3, upper: 0.3}
    - {name: Oa, lower: -0.3, upper: 0.3}

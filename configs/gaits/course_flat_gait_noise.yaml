# The flat gait of cmaes_library_hill_noise (the gait library trained at 1.5 times the servo
# target noise, docs/results/courses.md), as one gait. Walks flat ground and 5-degree descents.
#   bin/study replay THIS --runs 20 --seed 7
name: course_flat_gait_noise
source: "the flat gait of configs/gaits/cmaes_library_hill_noise.yaml (the rescore pick of results/cmaes_library_hill_noise, evaluation 61)"
genes:
  T: 236.864348931104
  A: -0.32121893067739604
  B: -0.24036501441825928
  Oc: -0.40092405478462523
  C: 0.22675025546921293
  Oj: 1.6599690494191963
  tj: 0.09608723852254375
  Dp: 0.5651101724746934
  Dn: 0.8687578844189967
  E: 0.2004637912487403
  th: 0.017763626090634577
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.3167505417388053
  Eb: 0.09464178808446655
  Ky: 0.4041329321416831
  Kl: 0.07698884330725164
  Kp: 0.11924381889385627
  Pr: -0.022846524861113937
  Kd: 0.010060532601492235
  Kr: 0
  Oa: 0.05643750398238839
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

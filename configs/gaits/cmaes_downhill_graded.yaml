# A gait that walks flat ground and 5-degree descents: evaluation 253 of
# configs/experiments/course/cmaes_downhill_graded.yaml (CMA-ES from the flat record on a course
# whose slope steepens 2, 3.5, 5 degrees down). The first gait here to walk down 5 degrees; the
# flat and ramp records fall within a metre of any descent (docs/results/courses.md):
#   bin/study replay THIS --runs 20 --seed 7 --set 'terrain={type: course, segments: [{length: 2}, {length: 3, angle_deg: -5}, {length: 2}]}'
name: cmaes_downhill_graded
source: "evaluation 253 of configs/experiments/course/cmaes_downhill_graded.yaml (seed 100)"
fitness: 120.07107904984045
genes:
  Pr: -0.017081753654023035
  Kp: 0.10486225506332048
  T: 240.0007672277837
  A: -0.33433875872852437
  B: -0.2519992871653316
  Oc: -0.4014490934510466
  C: 0.2118141800218533
  Oj: 1.6459918487545164
  tj: 0.09608723852254375
  Dp: 0.5651101724746934
  Dn: 0.8687578844189967
  E: 0.20275613939016884
  th: 0.017763626090634577
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.31001921779437336
  Eb: 0.08605435351636712
  Ky: 0.35379720019089156
  Kl: 0
  Oa: 0.05313349688555424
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

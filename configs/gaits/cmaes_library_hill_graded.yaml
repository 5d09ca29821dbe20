# The gait library optimised on the hill course, first stage: the rescore pick of
# configs/experiments/course/cmaes_library_hill_graded.yaml (evaluation 222; the flat gait is
# cmaes_downhill_graded with its heading loop retuned, the up gait the ramp record retuned so
# that the two hand over to each other; docs/results/courses.md):
#   bin/study replay THIS --runs 20 --seed 7
name: cmaes_library_hill_graded
source: "study rescore of results/cmaes_library_hill_graded: evaluation 222, validated mean score 149.64307755322096 over 10 runs"
fitness: 149.64307755322096
genes:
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
  Ky: 0.34481588102877314
  Kl: 0.12536101738264271
  Kp: 0.10486225506332048
  Pr: -0.017081753654023035
  Oa: 0.05313349688555424
  F: 0
  Fb: 0
  ta: 0
  up.T: 238.9721696674472
  up.A: -0.33867769903231004
  up.B: -0.23037894193322578
  up.Oc: -0.5593340173094565
  up.C: 0.2
  up.Oj: 1.7496059342267591
  up.tj: 0.09941331346316215
  up.Dp: 0.41476952969444986
  up.Dn: 0.7740659396707245
  up.E: 0.16911409571414507
  up.th: 0.1207747599329117
  up.Os: 1.57
  up.ts: 0
  up.Or: 0
  up.Cb: 0.23439902491796355
  up.Eb: 0.0725379275390496
  up.Ky: 1.132853221301362
  up.Kl: 0
  up.Kp: -0.27258997550561137
  up.Pr: -0.1205142555004145
  up.Oa: 0
  up.F: 0
  up.Fb: 0
  up.ta: 0
  Su: 0.046409121520988965
  Sd: 0.044
  Sf: 0.03592977013158807
  Sb: 0.9712474857990165
  Sc: 2.1969566157621827
  Zf: -0.001367389709975242
  Zu: 0
  Zd: 0
problem:
  type: walking
  runs: 4
  terrain: {type: course, course: hill}
  library:
    flat: configs/gaits/cmaes_downhill_graded.yaml
    up: configs/gaits/cmaes_ramp_pitch3.yaml
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 40.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Su, lower: 0.0, upper: 0.1}
    - {name: Sf, lower: 0.0, upper: 0.08}
    - {name: Sb, lower: 0.0, upper: 1.5}
    - {name: Sc, lower: 1.0, upper: 3.0}
    - {name: Zf, lower: -0.06, upper: 0.04}
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Kl, lower: -3.0, upper: 3.0}
    - {name: up.T, lower: 200, upper: 600}
    - {name: up.A, lower: -1.0, upper: -0.2}
    - {name: up.B, lower: -0.4, upper: 0.0}
    - {name: up.Oc, lower: -1.0, upper: 0.0}
    - {name: up.C, lower: 0.2, upper: 3.1}
    - {name: up.Oj, lower: 0.0, upper: 2.0}
    - {name: up.Ky, lower: -3.0, upper: 3.0}
    - {name: up.Cb, lower: 0.0, upper: 1.0}
    - {name: up.Kp, lower: -2.0, upper: 2.0}
    - {name: up.Pr, lower: -0.3, upper: 0.3}

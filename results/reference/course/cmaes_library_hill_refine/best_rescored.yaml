name: cmaes_library_hill_refine_best_rescored
source: "study rescore of results/cmaes_library_hill_refine: evaluation 234, validated mean score 111.37744536556616 over 10 runs"
fitness: 111.37744536556616
genes:
  T: 240.0007672277837
  A: -0.33433875872852437
  B: -0.2519992871653316
  Oc: -0.38047998223935786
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
  Ky: 0.4169020791920919
  Kl: 0.1370434441159869
  Kp: 0.12366106943728417
  Pr: -0.05452131188513279
  Oa: 0.07221349475788974
  F: 0
  Fb: 0
  ta: 0
  up.T: 244.35756669149276
  up.A: -0.2999108594154405
  up.B: -0.2382617842387836
  up.Oc: -0.5664067185775201
  up.C: 0.1236093876539716
  up.Oj: 1.7322198228275638
  up.tj: 0.09941331346316215
  up.Dp: 0.41476952969444986
  up.Dn: 0.7740659396707245
  up.E: 0.16911409571414507
  up.th: 0.1207747599329117
  up.Os: 1.57
  up.ts: 0
  up.Or: 0
  up.Cb: 0.19904029202839096
  up.Eb: 0.0725379275390496
  up.Ky: 1.3714667158546945
  up.Kl: 0
  up.Kp: -0.40222175190863196
  up.Pr: -0.1002433218534271
  up.Oa: 0
  up.F: 0
  up.Fb: 0
  up.ta: 0
  Su: 0.04554468578211666
  Sd: 0.044
  Sf: 0.04092785614653211
  Sb: 1.022405038800913
  Sc: 2.259159734728158
  Zf: -0.000719612685283394
  Zu: 0
  Zd: 0
problem:
  type: walking
  runs: 6
  terrain: {type: course, course: hill}
  library:
    flat: configs/gaits/cmaes_downhill_graded.yaml
    up: configs/gaits/cmaes_ramp_pitch3.yaml
  env: {servo_solve: coupled, integrator: {step: 0.001}, profile: datasheet}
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
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Kl, lower: -3.0, upper: 3.0}
    - {name: Kp, lower: -2.0, upper: 2.0}
    - {name: Pr, lower: -0.3, upper: 0.3}
    - {name: Oa, lower: -0.3, upper: 0.3}
    - {name: up.T, lower: 200, upper: 600}
    - {name: up.A, lower: -1.0, upper: -0.2}
    - {name: up.B, lower: -0.4, upper: 0.0}
    - {name: up.Oc, lower: -1.0, upper: 0.0}
    - {name: up.C, lower: 0.0, upper: 3.1}
    - {name: up.Oj, lower: 0.0, upper: 2.0}
    - {name: up.Ky, lower: -3.0, upper: 3.0}
    - {name: up.Cb, lower: 0.0, upper: 1.0}
    - {name: up.Kp, lower: -2.0, upper: 2.0}
    - {name: up.Pr, lower: -0.3, upper: 0.3}

name: cmaes_library_hill_down_best
source: study cmaes_library_hill_down, evaluation 10 (generation 1)
fitness: 158.92711824750413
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
  Ky: 0.4041329321416831
  Kl: 0.07698884330725164
  Kp: 0.10486225506332048
  Pr: -0.017081753654023035
  Oa: 0.05313349688555424
  F: 0
  Fb: 0
  ta: 0
  up.T: 231.77101421357338
  up.A: -0.32086575968023023
  up.B: -0.22995070885687838
  up.Oc: -0.5701887125950125
  up.C: 0.2198965340676088
  up.Oj: 1.7082589198828333
  up.tj: 0.09941331346316215
  up.Dp: 0.41476952969444986
  up.Dn: 0.7740659396707245
  up.E: 0.16911409571414507
  up.th: 0.1207747599329117
  up.Os: 1.57
  up.ts: 0
  up.Or: 0
  up.Cb: 0.23268645725827178
  up.Eb: 0.0725379275390496
  up.Ky: 1.0953911654465749
  up.Kl: 0
  up.Kp: -0.22250476660737295
  up.Pr: -0.11451507041771047
  up.Oa: 0
  up.F: 0
  up.Fb: 0
  up.ta: 0
  down.T: 242.51624380837893
  down.A: -0.3580522883602071
  down.B: -0.2687151153178369
  down.Oc: -0.47742388579458495
  down.C: 0.2545650183398656
  down.Oj: 1.6847158041497456
  down.tj: 0.09608723852254375
  down.Dp: 0.5651101724746934
  down.Dn: 0.8687578844189967
  down.E: 0.20275613939016884
  down.th: 0.017763626090634577
  down.Os: 1.57
  down.ts: 0
  down.Or: 0
  down.Cb: 0.31877638516086526
  down.Eb: 0.08605435351636712
  down.Ky: 0.3520207885115121
  down.Kl: 0.07698884330725164
  down.Kp: 0.13678903010181598
  down.Pr: 0.0037417363741389376
  down.Oa: 0.036514548272422453
  down.F: 0
  down.Fb: 0
  down.ta: 0
  Su: 0.04970175184156001
  Sd: 0.04042225131393826
  Sf: 0.03689104868715068
  Sb: 1.0221228731416345
  Sc: 2.225801031146335
  Zf: -0.002476695643189919
  Zu: 0
  Zd: -0.003374432163582748
problem:
  type: walking
  runs: 8
  terrain: {type: course, course: hill}
  library:
    flat: configs/gaits/course_flat_gait.yaml
    up: configs/gaits/course_up_gait.yaml
    down: configs/gaits/course_flat_gait.yaml
    switch: {Su: 0.04970175184156001, Sd: 0.044, Sf: 0.03689104868715068, Sb: 1.0221228731416345, Sc: 2.225801031146335, Zf: -0.002476695643189919, Zu: 0, Zd: 0}
  env: {servo_solve: coupled, integrator: {step: 0.001}, profile: datasheet}
  episode:
    control_tick: 0.025
    time_limit: 40.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Sd, lower: 0.0, upper: 0.1}
    - {name: Zd, lower: -0.06, upper: 0.04}
    - {name: down.T, lower: 200, upper: 600}
    - {name: down.A, lower: -1.0, upper: -0.2}
    - {name: down.B, lower: -0.4, upper: 0.0}
    - {name: down.Oc, lower: -1.0, upper: 0.0}
    - {name: down.C, lower: 0.0, upper: 3.1}
    - {name: down.Oj, lower: 0.0, upper: 2.0}
    - {name: down.Ky, lower: -3.0, upper: 3.0}
    - {name: down.Cb, lower: 0.0, upper: 1.0}
    - {name: down.Kp, lower: -2.0, upper: 2.0}
    - {name: down.Pr, lower: -0.3, upper: 0.3}
    - {name: down.Oa, lower: -0.3, upper: 0.3}

name: cmaes_library_hill_refine_best
source: study cmaes_library_hill_refine, evaluation 257 (generation 20)
fitness: 159.3504412159791
genes:
  T: 240.0007672277837
  A: -0.33433875872852437
  B: -0.2519992871653316
  Oc: -0.4015744929889068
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
  Ky: 0.4454346182338105
  Kl: 0.07941785034245807
  Kp: 0.077570166425867
  Pr: -0.037053071651544756
  Oa: 0.07490575801524724
  F: 0
  Fb: 0
  ta: 0
  up.T: 244.08188098995032
  up.A: -0.29862444025022694
  up.B: -0.23408383988285625
  up.Oc: -0.5832876160693307
  up.C: 0.20832360796027027
  up.Oj: 1.7371405128216344
  up.tj: 0.09941331346316215
  up.Dp: 0.41476952969444986
  up.Dn: 0.7740659396707245
  up.E: 0.16911409571414507
  up.th: 0.1207747599329117
  up.Os: 1.57
  up.ts: 0
  up.Or: 0
  up.Cb: 0.17268166777603522
  up.Eb: 0.0725379275390496
  up.Ky: 1.2176639399472622
  up.Kl: 0
  up.Kp: -0.4268590896833673
  up.Pr: -0.11407497701023658
  up.Oa: 0
  up.F: 0
  up.Fb: 0
  up.ta: 0
  Su: 0.0483826971110631
  Sd: 0.044
  Sf: 0.04325983616816055
  Sb: 1.0416999143577337
  Sc: 2.3266684158948117
  Zf: -0.00172016254671839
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

name: cmaes_library_trainset_best_rescored
source: "study rescore of results/cmaes_library_trainset: evaluation 57, validated mean score 78.17378578628964 over 40 runs"
fitness: 78.17378578628964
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
  up.T: 241.62010609852666
  up.A: -0.32086575968023023
  up.B: -0.22995070885687838
  up.Oc: -0.5374570648138595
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
  up.Kp: -0.3100648224430562
  up.Pr: -0.03590839180957267
  up.Kd: 0.01127680894239559
  up.Kr: 0
  up.Oa: -0.028019681358677495
  up.F: 0
  up.Fb: 0
  up.ta: 0
  down.T: 244.7000689766578
  down.A: -0.32376597202449475
  down.B: -0.2203721882669068
  down.Oc: -0.35990181921157305
  down.C: 0.18604774372078672
  down.Oj: 1.6847181835468814
  down.tj: 0.09608723852254375
  down.Dp: 0.5651101724746934
  down.Dn: 0.8687578844189967
  down.E: 0.20275613939016884
  down.th: 0.017763626090634577
  down.Os: 1.57
  down.ts: 0
  down.Or: 0
  down.Cb: 0.34015180048122645
  down.Eb: 0.08605435351636712
  down.Ky: -0.08820890090203637
  down.Kl: 0.07698884330725164
  down.Kp: 0.4669361903540499
  down.Pr: -0.042557204141033145
  down.Kd: 0.010972873967528683
  down.Kr: 0
  down.Oa: 0.11878185588182372
  down.F: 0
  down.Fb: 0
  down.ta: 0
  Su: 0.054037206669306906
  Sd: 0.05481625351176511
  Sf: 0.0374089598863872
  Sb: 0.8558847995264036
  Sc: 2.3326736992410475
  Zf: -0.002476695643189919
  Zu: 0
  Zd: 0.0001642617001690258
  St: 0
  Sl: 0
  Ss: 1
problem:
  type: walking
  runs: 16
  terrain: {type: course, random: {seeds: [101, 116], per_run: true}}
  library:
    flat: configs/gaits/course_flat_gait_noise.yaml
    up: configs/gaits/course_up_gait.yaml
    down: configs/gaits/course_down_gait.yaml
    switch: {Su: 0.04970175184156001, Sd: 0.05489284087353374, Sf: 0.03689104868715068, Sb: 1.0221228731416345, Sc: 2.225801031146335, Zf: -0.002476695643189919, Zu: 0, Zd: 0.0001642617001690258}
  env: {servo_solve: coupled, integrator: {step: 0.001}, profile: datasheet}
  episode:
    control_tick: 0.025
    time_limit: 40.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Su, lower: 0.02, upper: 0.09}
    - {name: Sd, lower: 0.01, upper: 0.09}
    - {name: Sf, lower: 0.005, upper: 0.05}
    - {name: Sb, lower: 0.05, upper: 1.5}
    - {name: Sc, lower: 0.5, upper: 3.49}
    - {name: up.T, lower: 200, upper: 600}
    - {name: up.Oc, lower: -1.0, upper: 0.0}
    - {name: up.Oa, lower: -0.3, upper: 0.3}
    - {name: up.Kp, lower: -2.0, upper: 2.0}
    - {name: up.Pr, lower: -0.3, upper: 0.3}
    - {name: down.T, lower: 200, upper: 600}
    - {name: down.Oc, lower: -1.0, upper: 0.0}
    - {name: down.Oa, lower: -0.3, upper: 0.3}
    - {name: down.Kp, lower: -2.0, upper: 2.0}
    - {name: down.Pr, lower: -0.3, upper: 0.3}
    - {name: up.Kd, lower: 0.0, upper: 0.025}
    - {name: down.Kd, lower: 0.0, upper: 0.025}

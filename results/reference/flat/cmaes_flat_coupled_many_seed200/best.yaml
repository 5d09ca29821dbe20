name: cmaes_flat_coupled_many_best
source: study cmaes_flat_coupled_many, evaluation 279 (generation 26)
fitness: 312.2115357824746
genes:
  T: 244.65819881988074
  A: -0.3642816008933978
  B: -0.2209114803755144
  Oc: -0.4761672859470839
  C: 0.3575726581788161
  Oj: 1.6415582396759296
  tj: 0.11481873298156328
  Dp: 0.6506102215849893
  Dn: 0.8276280275908002
  E: 0.11544967148933952
  th: 0.0330919541193837
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.27564370184542325
  Eb: 0.07329606921073002
  Ky: 0.24433104133733094
  Kl: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 8
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: 0.0, upper: 0.5}

name: cmaes_flat_three_engines4_best
source: study cmaes_flat_three_engines4, evaluation 71 (generation 6)
fitness: 176.96836205203851
genes:
  T: 282.1234220678988
  A: -0.25473135831344185
  B: -0.22024332954774173
  Oc: -0.45394685231228527
  C: 0.4682618010632747
  Oj: 1.6625456704574826
  tj: 0.0980421048488204
  Dp: 0.5322724000823148
  Dn: 0.8428476886023363
  E: 0.33125491094840936
  th: 0.0055578454849452424
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.31106768677198327
  Eb: 0.10920115134992434
  Ky: 0.4141890546281513
  Kl: 0
  Kp: 0.06362267434301416
  Pr: 0.03136123917160197
  Kd: 5.08968946107766e-05
  Kr: 0
  Oa: -0.03617911981955807
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 4
  engines: [simbody, mujoco, bullet]
  engines_combine: worst
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}, profile: datasheet}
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
    - {name: Kp, lower: -0.5, upper: 0.5}
    - {name: Pr, lower: -0.1, upper: 0.1}
    - {name: Kd, lower: 0.0, upper: 0.025}
    - {name: Oa, lower: -0.1, upper: 0.1}

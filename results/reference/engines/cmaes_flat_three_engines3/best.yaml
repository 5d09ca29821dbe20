name: cmaes_flat_three_engines3_best
source: study cmaes_flat_three_engines3, evaluation 157 (generation 15)
fitness: 155.56952830930408
genes:
  T: 291.2665903239706
  A: -0.23224514554935516
  B: -0.18804537694458096
  Oc: -0.49235068152001954
  C: 0.38696123382022307
  Oj: 1.7036105853018801
  tj: 0.11931263526645734
  Dp: 0.4592947699441976
  Dn: 0.914839063762182
  E: 0.30819740942994023
  th: 0.01832647885303569
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.24396381021102337
  Eb: 0.07834227631330631
  Ky: 0.38436858519167727
  Kl: 0
  Kp: 0
  Pr: 0
  Kd: 0
  Kr: 0
  Oa: 0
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

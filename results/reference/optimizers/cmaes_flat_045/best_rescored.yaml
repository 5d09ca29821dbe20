name: cmaes_flat_045_best_rescored
source: "study rescore of results/cmaes_flat_045: evaluation 1450, validated fitness 2.344514623127573 over 10 runs"
fitness: 2.344514623127573
genes:
  T: 260.28119771386247
  A: -0.35941061160351795
  B: -0.15376409635633415
  Oc: -0.4725482369910664
  C: 0.4669734050790799
  Oj: 1.6757258659251135
  tj: 0.20237049106713748
  Dp: 0.37389439634768495
  Dn: 0.9323311232860195
  E: 0.15195120897305284
  th: 0.06046973964357342
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.1920186853672056
  Eb: 0.08276106736314734
  Ky: 0.2789092455065874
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
  runs: 2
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
  objectives: [cost_of_transport, speed_gap, fall_share]
  objective_weights: [1, 10, 2]
  target_speed: 0.45
  reference_point: [5, 0.5, 1]

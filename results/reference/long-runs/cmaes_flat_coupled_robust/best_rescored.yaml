name: cmaes_flat_coupled_robust_best_rescored
source: "study rescore of results/cmaes_flat_coupled_robust: evaluation 55, validated mean score 401.29276036998266 over 10 runs"
fitness: 401.29276036998266
genes:
  T: 233.87015367152847
  A: -0.35375891114107416
  B: -0.2245503148238798
  Oc: -0.4757541995337839
  C: 0.2569852649891408
  Oj: 1.6525798639262645
  tj: 0.10357888089356684
  Dp: 0.5730881672148072
  Dn: 0.8879229075355501
  E: 0.11785093428431206
  th: 0.021004580562330004
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.27989393150197434
  Eb: 0.08637142747031196
  Ky: 0.2892714324781106
  Kl: 0
problem:
  type: walking
  runs: 3
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 20.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05, push_stddev: 1.5}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: 0.0, upper: 0.5}

name: cmaes_flat_three_engines5_best_rescored
source: "study rescore of results/cmaes_flat_three_engines5: evaluation 50, validated worst-engine mean score 154.0194676150439 over 6 runs on each of simbody, mujoco, bullet"
fitness: 154.0194676150439
genes:
  T: 236.26482835435212
  A: -0.22730212403560546
  B: -0.19106661748448872
  Oc: -0.45341185066522843
  C: 0.32497673297432444
  Oj: 1.623426178516412
  tj: 0.11393088028216944
  Dp: 0.34513412066260113
  Dn: 0.6807117869419023
  E: 0.3249165051375737
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.1911449749772918
  Eb: 0.04161402844702714
  Ky: 0.40191503923898436
  Kl: 0
  Kp: 0.031006423322757604
  Pr: -0.010474151148087127
  Kd: 0
  Kr: 0
  Oa: -0.004140860852855227
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 3
  engines: [simbody, mujoco, bullet]
  engines_combine: worst
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}, profile: datasheet}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
    start_pose: gait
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

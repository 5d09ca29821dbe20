name: cmaes_ramp25_three_engines_best_rescored
source: "study rescore of results/cmaes_ramp25_three_engines: evaluation 283, validated worst-engine mean score 89.36842809288657 over 6 runs on each of simbody, mujoco, bullet"
fitness: 89.36842809288657
genes:
  T: 295.0554532826115
  A: -0.17857915129856228
  B: -0.178521571340164
  Oc: -0.4840040955763658
  C: 0.3339263048147904
  Oj: 1.7208005365409798
  tj: 0.08015328590439989
  Dp: 0.5056669191947626
  Dn: 0.8190547563442228
  E: 0.2550894997486733
  th: 0.07178434292881808
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.202779194900074
  Eb: 0.17078112360057016
  Ky: 1.0222465891409067
  Kl: 0
  Kp: -0.14023703977065827
  Pr: -0.013495620568132416
  Kd: 0
  Kr: 0
  Oa: 0.024997880842727804
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 2
  engines: [simbody, mujoco, bullet]
  engines_combine: worst
  terrain: {type: ramp, ramp_angle_deg: 2.5}
  env: {servo_solve: coupled, integrator: {step: 0.001}, profile: datasheet}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: T, lower: 200, upper: 600}
    - {name: A, lower: -1.0, upper: -0.1}
    - {name: B, lower: -0.4, upper: 0.0}
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: C, lower: 0.2, upper: 3.1}
    - {name: Oj, lower: 0.0, upper: 2.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Kp, lower: -2.0, upper: 2.0}
    - {name: Pr, lower: -0.3, upper: 0.3}
    - {name: Oa, lower: -0.3, upper: 0.3}

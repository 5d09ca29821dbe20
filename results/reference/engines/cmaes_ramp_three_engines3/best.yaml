name: cmaes_ramp_three_engines3_best
source: study cmaes_ramp_three_engines3, evaluation 57 (generation 5)
fitness: 45.82843659185093
genes:
  T: 250.53627213111486
  A: -0.3367660415075181
  B: -0.18470509106302857
  Oc: -0.48269989663329593
  C: 0.40576209175821554
  Oj: 1.6763851238491332
  tj: 0.07954143750667289
  Dp: 0.4844722787194424
  Dn: 0.8390560633994187
  E: 0.21313007610905568
  th: 0.04783808592701058
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.2512466891179741
  Eb: 0.18678551083052514
  Ky: 0.7162189183108092
  Kl: 0
  Kp: -0.2080079009867939
  Pr: -0.005052638284674615
  Kd: 0
  Kr: 0
  Oa: 0.004973539930854087
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 2
  engines: [simbody, mujoco, bullet]
  engines_combine: worst
  terrain: {type: ramp, ramp_angle_deg: 5.0}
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

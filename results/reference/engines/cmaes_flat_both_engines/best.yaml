name: cmaes_flat_both_engines_best
source: study cmaes_flat_both_engines, evaluation 186 (generation 17)
fitness: 256.28628144083564
genes:
  T: 239.95041684821666
  A: -0.2958559453200116
  B: -0.25694338402567624
  Oc: -0.48439549082600697
  C: 0.2
  Oj: 1.7524231734237763
  tj: 0.129675228124964
  Dp: 0.4902680897640653
  Dn: 0.7041650775032046
  E: 0.17032975111118953
  th: 0.027084709232940197
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.3653087369962939
  Eb: 0.031821945102909886
  Ky: 0.3189833143130711
  Kl: 0
  Kp: 0
  Pr: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 2
  engines: [simbody, mujoco]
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

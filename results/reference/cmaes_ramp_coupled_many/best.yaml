name: cmaes_ramp_coupled_many_best
source: study cmaes_ramp_coupled_many, evaluation 293 (generation 27)
fitness: 253.2849289227489
genes:
  T: 245.0896805179362
  A: -0.2810141351889879
  B: -0.2903719062588954
  Oc: -0.4822973301339787
  C: 0.35104704255788466
  Oj: 1.6934000218798497
  tj: 0.10757320349982635
  Dp: 0.38210367393959543
  Dn: 0.8720280580694413
  E: 0.20880606708467495
  th: 0.007595414369935513
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.2967524928366557
  Eb: 0.14748659930340816
  Ky: 0.6529962067568844
  Kl: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 6
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}

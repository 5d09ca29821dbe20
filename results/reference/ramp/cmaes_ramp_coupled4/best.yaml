name: cmaes_ramp_coupled4_best
source: study cmaes_ramp_coupled4, evaluation 124 (generation 12)
fitness: 244.272398363938
genes:
  T: 247.49020779774906
  A: -0.2931388092504976
  B: -0.27495251363298034
  Oc: -0.5289740489775285
  C: 0.31455474219887697
  Oj: 1.7347933129338309
  tj: 0.1023406290557616
  Dp: 0.36623213769567964
  Dn: 0.8686965840667391
  E: 0.20946769638064364
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.2652637807910391
  Eb: 0.18627716520690935
  Ky: 0.5442800199573554
  Kl: 0
problem:
  type: walking
  runs: 3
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

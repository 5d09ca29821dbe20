name: cmaes_ramp_coupled3_best
source: study cmaes_ramp_coupled3, evaluation 557 (generation 51)
fitness: 192.46333465759903
genes:
  T: 262.98584909691624
  A: -0.33493270878252035
  B: -0.25868549064991364
  Oc: -0.590478905169544
  C: 0.32094947434751925
  Oj: 1.7242971282144814
  tj: 0.09336410522702256
  Dp: 0.34451202830697486
  Dn: 0.9966061492019647
  E: 0.2177944490864555
  th: 0.05089995338104845
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.2464785423510477
  Eb: 0.21982813172580934
  Ky: 0.6657373543018039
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

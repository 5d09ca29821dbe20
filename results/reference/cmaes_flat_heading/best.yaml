name: cmaes_flat_heading_best
source: study cmaes_flat_heading, evaluation 27 (generation 3)
fitness: 214.5060297187862
genes:
  T: 349.8108230743088
  A: -0.42676600761905903
  B: -0.0757275405012825
  Oc: -0.49284471739318236
  C: 0.37428923919316837
  Oj: 1.7309977503707448
  tj: 0.08505516380265045
  Dp: 0.4750581729569275
  Dn: 0.7303918715058746
  E: 0.18733108491553185
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: -0.22849894515645586
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the physics of sessions 1-6
  runs: 3
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Ky, lower: -3.0, upper: 3.0}

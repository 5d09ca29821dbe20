name: cmaes_ramp_best
source: study cmaes_ramp, evaluation 2217 (generation 222)
fitness: 30.63839646365976
genes:
  T: 544.7992129369604
  A: -0.35218523688944714
  B: -0.3619615409908616
  Oc: -0.3079171328641167
  C: 0.6589485488677664
  Oj: 0.7263997543310318
  tj: 0.12145340652031168
  Dp: 0.12851430377190826
  Dn: 0.8731097913138086
  E: 0.2086170308576496
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the physics of sessions 1-6
  runs: 3
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

name: cmaes_flat_coupled2_best
source: study cmaes_flat_coupled2, evaluation 89 (generation 9)
fitness: 309.96501886722143
genes:
  T: 241.39463698496408
  A: -0.3520915132180831
  B: -0.2616274180576964
  Oc: -0.47530827015337207
  C: 0.296606518296202
  Oj: 1.662884780237154
  tj: 0.09011457072918011
  Dp: 0.4819263073378163
  Dn: 0.8808933087271636
  E: 0.18442456970667648
  th: 0.03666536238311413
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.2801669780435173
  Eb: 0.008507465973986848
  Ky: 0.34342372272901117
  Kl: 0
problem:
  type: walking
  runs: 3
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: 0.0, upper: 0.5}

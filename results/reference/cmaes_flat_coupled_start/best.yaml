name: cmaes_flat_coupled_start_best
source: study cmaes_flat_coupled_start, evaluation 294 (generation 27)
fitness: 78.05792159051651
genes:
  T: 242.58724859868525
  A: -0.37109621519873315
  B: -0.2214554292682869
  Oc: -0.4575994837543191
  C: 0.3180867671932409
  Oj: 1.5562480814654
  tj: 0.11352343399189727
  Dp: 0.5037342555015569
  Dn: 0.8341615317381275
  E: 0.14150794300781006
  th: 0.025101821753378755
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.289854441355085
  Eb: 0.0579070961427764
  Ky: 0.2753023766904858
  Kl: 0
problem:
  type: walking
  runs: 20
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 4.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: 0.0, upper: 0.5}

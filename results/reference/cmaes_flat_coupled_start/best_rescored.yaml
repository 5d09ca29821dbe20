name: cmaes_flat_coupled_start_best_rescored
source: "study rescore of results/cmaes_flat_coupled_start: evaluation 164, validated mean score 74.15518677946008 over 40 runs"
fitness: 74.15518677946008
genes:
  T: 243.89623127914234
  A: -0.3789186117710064
  B: -0.21138991018652237
  Oc: -0.4664871327936473
  C: 0.3063725075900052
  Oj: 1.6137727148393695
  tj: 0.11951959148782168
  Dp: 0.5237335225053127
  Dn: 0.8523412929938246
  E: 0.13406979936620414
  th: 0.02843075578390612
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.27223229648237246
  Eb: 0.057835987325457826
  Ky: 0.2573801106797537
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

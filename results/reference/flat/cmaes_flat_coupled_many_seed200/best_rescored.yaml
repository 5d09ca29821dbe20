name: cmaes_flat_coupled_many_best_rescored
source: "study rescore of results/cmaes_flat_coupled_many_seed200: evaluation 284, validated mean score 258.18490227442715 over 20 runs"
fitness: 258.18490227442715
genes:
  T: 234.8436857808493
  A: -0.3629006417361582
  B: -0.22480502849967504
  Oc: -0.4859509660825534
  C: 0.3180215720594586
  Oj: 1.6847316674722796
  tj: 0.10749298202316586
  Dp: 0.6506960323148808
  Dn: 0.842460266661874
  E: 0.13192930393429042
  th: 0.023281865866638565
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.2789281286748474
  Eb: 0.0706748606661747
  Ky: 0.2353913403658222
  Kl: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 8
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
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

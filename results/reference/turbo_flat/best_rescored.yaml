name: turbo_flat_best_rescored
source: "study rescore of results/turbo_flat: evaluation 295, validated mean score 27.23603301357314 over 10 runs"
fitness: 27.23603301357314
genes:
  T: 447.9865724274772
  A: -0.6552267063733048
  B: -0.1329496272441218
  Oc: -0.16933247762600057
  C: 0.7750199411064798
  Oj: 0.34194693045375507
  tj: 0.08817532672345771
  Dp: 0.30450882944463475
  Dn: 0.8864851211197606
  E: 0.19469411093337388
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0
  Kl: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 3
  terrain: {type: flat}
  episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  env:
    servo_solve: coupled
    integrator:
      step: 0.001

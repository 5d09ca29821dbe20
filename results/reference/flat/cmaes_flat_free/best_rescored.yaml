name: cmaes_flat_free_best_rescored
source: "study rescore of results/cmaes_flat_free: evaluation 1961, validated mean score 282.71788711417565 over 10 runs"
fitness: 282.71788711417565
genes:
  T: 345.3934297762265
  A: -0.5884852695753857
  B: -0.26820757550897323
  Oc: -0.49758240145865545
  C: 0.3435443969749813
  Oj: 1.5008780537241815
  tj: 0.1742481009316908
  Dp: 0.9005306632337592
  Dn: 0.6145603186179901
  E: 0.2638129787809804
  th: 0.08274042050413442
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.34883642920658026
  Eb: 0.0713064911437312
  Ky: 0
  Kl: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3
  terrain: {type: flat}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}

name: cmaes_ramp_pitch2_best_rescored
source: "study rescore of results/cmaes_ramp_pitch2: evaluation 492, validated mean score 215.07405204665892 over 10 runs"
fitness: 215.07405204665892
genes:
  T: 246.87995223092042
  A: -0.2956230225211173
  B: -0.2552953807690499
  Oc: -0.6141057614562813
  C: 0.29110940089164256
  Oj: 1.7368016848959051
  tj: 0.13883566575975023
  Dp: 0.4205575416797116
  Dn: 0.7892660928303932
  E: 0.15826706578582328
  th: 0.09946230277018556
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.18467771519833012
  Eb: 0.08409699011359659
  Ky: 0.7437688242992544
  Kl: 0
  Kp: -0.09931495934408363
  Pr: -0.06596415416872076
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 5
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
    - {name: Kp, lower: -2.0, upper: 2.0}
    - {name: Pr, lower: -0.3, upper: 0.3}

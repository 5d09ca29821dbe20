name: cmaes_ramp_coupled3_best_rescored
source: "study rescore of results/cmaes_ramp_coupled3: evaluation 553, validated mean score 175.50852107231054 over 10 runs"
fitness: 175.50852107231054
genes:
  T: 264.71691873198745
  A: -0.33271517316472876
  B: -0.2595690285246425
  Oc: -0.5934479048053787
  C: 0.3375732598091211
  Oj: 1.7277334140408434
  tj: 0.09446392619295584
  Dp: 0.3376256623885491
  Dn: 0.9775555716176235
  E: 0.20837909660314044
  th: 0.07305201816576547
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.22706093864537524
  Eb: 0.21030701418884443
  Ky: 0.6449479785496894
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

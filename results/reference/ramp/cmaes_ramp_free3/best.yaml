name: cmaes_ramp_free3_best
source: study cmaes_ramp_free3, evaluation 1089 (generation 100)
fitness: 280.2078173765764
genes:
  T: 246.44085253255858
  A: -0.4416235166601251
  B: -0.20533988071156012
  Oc: -0.1901057439735121
  C: 0.3795913281239637
  Oj: 1.4398598177627975
  tj: 0.14785512035107276
  Dp: 0.06453990269536833
  Dn: 0.15435546815605364
  E: 0.06159702309328986
  th: 0.15561981082625992
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.05682859825395566
  Eb: 0.2504179104095877
  Ky: 0.8086415533006583
  Kl: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: th, lower: 0.0, upper: 0.5}

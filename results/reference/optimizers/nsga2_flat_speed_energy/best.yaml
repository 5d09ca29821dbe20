name: nsga2_flat_speed_energy_best
source: study nsga2_flat_speed_energy, evaluation 274 (generation 12)
fitness: 0.6858725852254097
genes:
  T: 246.08825767430017
  A: -0.390360227183371
  B: -0.20869341698499377
  Oc: -0.4616452814913176
  C: 0.3099727641262666
  Oj: 1.6807202385496136
  tj: 0.11376174191382571
  Dp: 0.4461546963258684
  Dn: 0.8208291946150998
  E: 0.16232041328136598
  th: 0.016573343745518325
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.32179109493171065
  Eb: 0.07467089671399953
  Ky: 0.28407471344495916
  Kl: 0
  Kp: 0
  Pr: 0
  Kd: 0
  Kr: 0
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 2
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}, profile: datasheet}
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
  objectives: [speed, cost_of_transport]
  reference_point: [0, 5]

name: paper_ramp_best_rescored
source: "study rescore of results/paper_ramp: evaluation 1964, validated mean score 168.47964210307708 over 10 runs"
fitness: 168.47964210307708
genes:
  T: 181.05060877443356
  A: -0.7022474833628022
  B: -0.11769099822436697
  Oc: -0.2522864518555818
  C: 2.153515934288052
  Oj: 0.6140596005558819
  tj: 0.30033101019525194
  Dp: 0.5677318046722442
  Dn: 0.7723889928390761
  E: -0.4873187482919978
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
  Ky: 0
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
  runs: 3
  env: {engine: bullet, profile: vrep_nao, servo_solve: coupled, integrator: {step: 0.001}}
  terrain: {type: ramp, ramp_angle_deg: 5.0, ramp_start_x: 0.694}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}

name: paper_ramp_simbody_best
source: study paper_ramp_simbody, evaluation 1527 (generation 14)
fitness: 76.91638063637484
genes:
  T: 395.5316658572644
  A: -0.6074296903033422
  B: 0.08883431621056075
  Oc: -0.3390210595507286
  C: 1.1652784308576858
  Oj: 1.6248790159660584
  tj: 0.16210776381187186
  Dp: 0.5021465107786665
  Dn: 0.2530813759183229
  E: -0.04306834047028829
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
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 3
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  env:
    profile: datasheet
    servo_solve: coupled
    integrator:
      step: 0.001

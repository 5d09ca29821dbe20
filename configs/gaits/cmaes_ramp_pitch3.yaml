# The fastest reliable ramp gait (default physics: coupled servos, 1 ms steps): the rescore pick
# of configs/cmaes_ramp_pitch3.yaml (results/reference/ramp/cmaes_ramp_pitch3/best_rescored.yaml),
# pitch loop on (Kp -0.22, Pr -0.07): 1 of 110 unseen 15 s ramp runs stopped at 0.49 m/s
# (32/80 with Kp = 0); 10/10 long runs past 111 m up the ramp, 7/10 to 200 m (3 stop on the
# 1 m drift rule after 150-190 m; docs/results/ramp.md):
#   bin/study replay THIS --runs 10 --seed 4242 --no-time-limit --max-distance 200
name: cmaes_ramp_pitch3
source: "study rescore of results/cmaes_ramp_pitch3: evaluation 335, validated mean score 236.57062010813237 over 10 runs"
fitness: 236.57062010813237
genes:
  T: 237.2575927545972
  A: -0.290875713015852
  B: -0.2783315246771369
  Oc: -0.6278383331626131
  C: 0.285190174422885
  Oj: 1.7329848229025095
  tj: 0.09941331346316215
  Dp: 0.41476952969444986
  Dn: 0.7740659396707245
  E: 0.16911409571414507
  th: 0.1207747599329117
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0.20109835622867397
  Eb: 0.0725379275390496
  Ky: 0.8732076223034295
  Kl: 0
  Kp: -0.21585462802070032
  Pr: -0.06733527720926971
  Oa: 0
  F: 0
  Fb: 0
  ta: 0
problem:
  type: walking
  runs: 8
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

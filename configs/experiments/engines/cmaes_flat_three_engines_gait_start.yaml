# A flat gait for all three engines from the flat record again (configs/gaits/
# cmaes_flat_coupled_many.yaml, 0.67 m/s on Simbody), now with every episode started in the
# gait's first pose (episode.start_pose: gait): from that start the record walks Bullet for
# 7.3 s on average against 2.6 s from the authors' stand. The feedback genes (torso pitch loop,
# pitch rate, ankle lean) free from the start; 3 runs per engine per evaluation, worst engine
# scored, sigma 0.1, 200 evaluations, then rescored on every engine.
# docs/results/engines.md, "Gaits for all three engines".
# Run: bin/study run configs/experiments/engines/cmaes_flat_three_engines_gait_start.yaml
study: cmaes_flat_three_engines_gait_start
seed: 306
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 3
  engines: [simbody, mujoco, bullet]
  engines_combine: worst
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
    start_pose: gait
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}    # knee amplitude, second half-cycle (paper: 0)
    - {name: Eb, lower: 0.0, upper: 0.5}    # hip roll amplitude, second half-cycle (paper: 0)
    - {name: th, lower: 0.0, upper: 0.5}    # hip pitch phase, cycles (paper: 0)
    - {name: Ky, lower: 0.0, upper: 0.5}    # the heading loop's gain
    - {name: Kp, lower: -0.5, upper: 0.5}   # torso pitch loop gain
    - {name: Pr, lower: -0.1, upper: 0.1}   # its pitch reference, rad
    - {name: Kd, lower: 0.0, upper: 0.025}  # torso pitch rate into the ankles
    - {name: Oa, lower: -0.1, upper: 0.1}   # ankle lean, rad
optimizer:
  name: cmaes
  start: configs/gaits/cmaes_flat_coupled_many.yaml
  params: {sigma0: 0.1}
budget:
  max_evaluations: 200
rescore: {top: 8, runs: 6}

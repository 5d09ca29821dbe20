# Stage 3 of cmaes_flat_three_engines_gait_start.yaml: CMA-ES from stage 2's cross-engine rescore
# pick (0.46, 0.45, 0.40 m/s on Simbody, MuJoCo, Bullet), every episode started in the gait's
# first pose, 4 runs per engine per evaluation, worst engine scored, sigma 0.03, 160 evaluations,
# then rescored on every engine. docs/results/engines.md, "Gaits for all three engines".
# Run: bin/study run configs/experiments/engines/cmaes_flat_three_engines_gait_start3.yaml
study: cmaes_flat_three_engines_gait_start3
seed: 308
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 4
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
  start: results/reference/engines/cmaes_flat_three_engines_gait_start2/best_rescored.yaml
  params: {sigma0: 0.03}
budget:
  max_evaluations: 160
rescore: {top: 8, runs: 6}

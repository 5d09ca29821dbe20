# A ramp gait for all three engines from stage 4's flat gait for all three
# (results/reference/engines/cmaes_flat_three_engines4/best_rescored.yaml): CMA-ES at small
# steps over the genes a climb moves (period, hip pitch amplitude, knee offset, the pitch loop,
# the ankle lean, the heading loop), every evaluation walking the same 2 noisy 15 s runs up the
# 5-degree ramp on Simbody, MuJoCo and Bullet, each at its own default contact settings,
# scoring the worst engine's mean. The datasheet robot throughout. Best 26.1 in 200 evaluations:
# no ramp gait for all three (docs/results/engines.md, "Gaits for all three engines").
# Run: bin/study run configs/experiments/engines/cmaes_ramp_three_engines4.yaml
study: cmaes_ramp_three_engines4
seed: 313
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 2
  engines: [simbody, mujoco, bullet]
  engines_combine: worst
  terrain: {type: ramp, ramp_angle_deg: 5.0}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: T, lower: 200, upper: 600}
    - {name: A, lower: -1.0, upper: -0.1}
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: Ky, lower: 0.0, upper: 1.0}
    - {name: Kp, lower: -0.5, upper: 0.5}
    - {name: Pr, lower: -0.1, upper: 0.1}
    - {name: Oa, lower: -0.1, upper: 0.1}
optimizer:
  name: cmaes
  start: results/reference/engines/cmaes_flat_three_engines4/best_rescored.yaml
  params: {sigma0: 0.04}
budget:
  max_evaluations: 200
rescore: {top: 6, runs: 6}

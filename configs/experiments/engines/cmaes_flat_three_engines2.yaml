# Stage 2 of cmaes_flat_three_engines.yaml: CMA-ES from its pick (evaluation 285, every run of
# it on every engine walked its 15 s, at 0.23-0.29 m/s), a smaller step (sigma 0.05), 500
# evaluations; the same problem, scoring the worst of Simbody, MuJoCo and Bullet.
# docs/results/engines.md, "Gaits for all three engines".
# Run: bin/study run configs/experiments/engines/cmaes_flat_three_engines2.yaml
study: cmaes_flat_three_engines2
seed: 302
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 2
  engines: [simbody, mujoco, bullet]
  engines_combine: worst
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}    # knee amplitude, second half-cycle (paper: 0)
    - {name: Eb, lower: 0.0, upper: 0.5}    # hip roll amplitude, second half-cycle (paper: 0)
    - {name: th, lower: 0.0, upper: 0.5}    # hip pitch phase, cycles (paper: 0)
    - {name: Ky, lower: 0.0, upper: 0.5}    # the heading loop's gain
optimizer:
  name: cmaes
  start: results/reference/engines/cmaes_flat_three_engines
  params: {sigma0: 0.05}
budget:
  max_evaluations: 500

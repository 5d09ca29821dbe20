# A flat gait for all three engines: CMA-ES from the flat record
# (configs/gaits/cmaes_flat_coupled_many.yaml, which falls within 2-4 s on MuJoCo and Bullet),
# every evaluation walking the same 2 noisy 15 s runs on Simbody, MuJoCo and Bullet, each at its
# own default contact settings, and scoring the worst engine's mean. The datasheet robot
# throughout. docs/results/engines.md, "Gaits for all three engines".
# Run: bin/study run configs/experiments/engines/cmaes_flat_three_engines.yaml
study: cmaes_flat_three_engines
seed: 300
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
  start: configs/gaits/cmaes_flat_coupled_many.yaml
  params: {sigma0: 0.1}
budget:
  max_evaluations: 400

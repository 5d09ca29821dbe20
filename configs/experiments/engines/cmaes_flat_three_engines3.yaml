# Stage 3 of cmaes_flat_three_engines.yaml: CMA-ES from stage 2's cross-engine rescore pick
# (evaluation 466), 4 runs per engine per evaluation (stage 2's 2 were too few: its study best
# fell in 3/20, 12/20 and 15/20 unseen runs on Simbody, MuJoCo and Bullet), sigma 0.04, 200
# evaluations, then rescored on every engine. docs/results/engines.md, "Gaits for all three
# engines".
# Run: bin/study run configs/experiments/engines/cmaes_flat_three_engines3.yaml
study: cmaes_flat_three_engines3
seed: 303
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
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}    # knee amplitude, second half-cycle (paper: 0)
    - {name: Eb, lower: 0.0, upper: 0.5}    # hip roll amplitude, second half-cycle (paper: 0)
    - {name: th, lower: 0.0, upper: 0.5}    # hip pitch phase, cycles (paper: 0)
    - {name: Ky, lower: 0.0, upper: 0.5}    # the heading loop's gain
optimizer:
  name: cmaes
  start: results/reference/engines/cmaes_flat_three_engines2/best_rescored.yaml
  params: {sigma0: 0.04}
budget:
  max_evaluations: 200
rescore: {top: 8, runs: 6}

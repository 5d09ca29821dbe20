# The Bullet-only twin of cmaes_flat_three_engines.yaml: the same seed, start, genes, runs, sigma
# and budget, every evaluation on Bullet alone (its default contact settings, the datasheet
# robot), to measure how fast a gait tuned for Bullet only walks there: the bound Bullet puts on
# a gait for all three engines. docs/results/engines.md, "Gaits for all three engines".
# Run: bin/study run configs/experiments/engines/cmaes_flat_bullet_only.yaml
study: cmaes_flat_bullet_only
seed: 300
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 2
  terrain: {type: flat}
  env: {engine: bullet, servo_solve: coupled, integrator: {step: 0.001}}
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
rescore: {top: 8, runs: 6}

# The Simbody-only twin of cmaes_flat_both_engines.yaml: the same seed, start, genes, runs and
# budget, every evaluation on Simbody only. docs/engines.md, "Cross-engine-robust optimisation".
# Run: bin/study run configs/experiments/engines/cmaes_flat_simbody_only.yaml --threads 1
study: cmaes_flat_simbody_only
seed: 100
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 2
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
  params: {sigma0: 0.05}
budget:
  max_evaluations: 360

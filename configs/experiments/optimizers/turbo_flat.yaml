# The paper's flat-floor problem (configs/experiments/paper/paper_flat_simbody.yaml: its 10 genes, 3
# runs of 15 s, noise, default physics) solved by trust-region Bayesian optimization in the budget
# of 300 evaluations, with the settings that did best in configs/bench/walking_turbo_variants.yaml:
# scores rank-transformed for the GP, a 60-point first design. About 2 minutes on 2 cores. Measured
# (seed 100): best 32.5 only; its 60-point design found nothing above 15 and the trust region
# climbed from there. The bench seeds 1-3 gave 77-199: the seed decides.
# Run: bin/study run configs/experiments/optimizers/turbo_flat.yaml
study: turbo_flat
seed: 100
threads: 0
checkpoint_every: 1
problem:
  type: walking
  runs: 3
  terrain: {type: flat}
  episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
optimizer:
  name: turbo
  params: {output_transform: rank, initial_points: 60}
budget:
  max_evaluations: 300
# After the run: re-walk the 10 best evaluations 10 times on unseen seeds (study rescore).
rescore: {top: 10, runs: 10}

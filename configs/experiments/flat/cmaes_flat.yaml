# The paper's flat-floor problem (configs/experiments/paper/paper_flat_simbody.yaml) solved by
# CMA-ES instead of the GA, with the GA's evaluation budget.
# Run: bin/study run configs/experiments/flat/cmaes_flat.yaml
study: cmaes_flat
seed: 100                 # the authors' GAlib seed
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3                 # each individual walks 3 times; fitness = mean equation-5 score
  terrain: {type: flat}
  episode:
    control_tick: 0.025   # 25 ms: the paper halved V-REP's default 50 ms
    time_limit: 15.0      # 600 ticks
    fall_drop: 0.15       # fall: torso 0.15 m below its highest height so far
  # The paper's 3 runs of one individual differ (V-REP is not deterministic); a small seeded
  # perturbation gives our 3 runs the same role. Magnitudes: docs/environment.md.
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  # genome: the default is Table 1 with the authors' bounds (GenomeSpec::PaperDefault)
optimizer:
  name: cmaes             # beyond the paper: CMA-ES with BIPOP restarts on the same problem
  params: {restarts: bipop}
budget:
  max_evaluations: 2550  # the paper GA's budget (150 + 20 x 120)
# After the run: re-walk the 10 best evaluations 10 times on unseen seeds (study rescore).
rescore: {top: 10, runs: 10}

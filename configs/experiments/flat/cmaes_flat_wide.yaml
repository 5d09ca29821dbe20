# Beyond the paper: the flat problem of configs/experiments/flat/cmaes_flat.yaml with the gene bounds that the
# CMA-ES and CRS2 bests press against widened (hip neutral Oc, knee amplitude C, arm swing
# Dp/Dn). Everything physical is unchanged; only the search space grows.
# Run: bin/study run configs/experiments/flat/cmaes_flat_wide.yaml
study: cmaes_flat_wide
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
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:                 # authors' bounds in brackets
    - {name: Oc, lower: -1.0, upper: 0.0}   # [-0.5, 0.0]: cmaes_flat's best sits at -0.49..-0.5
    - {name: C, lower: 0.0, upper: 3.1}     # [0.2, 3.1]: crs2_flat's best sits at 0.2
    - {name: Dp, lower: 0.0, upper: 1.5}    # [0, 1]: crs2's bests sit at 1
    - {name: Dn, lower: 0.0, upper: 1.5}    # [0, 1]
optimizer:
  name: cmaes             # CMA-ES with BIPOP restarts, as configs/experiments/flat/cmaes_flat.yaml
  params: {restarts: bipop}
budget:
  max_evaluations: 2550  # the paper GA's budget (150 + 20 x 120)
# After the run: re-walk the 10 best evaluations 10 times on unseen seeds (study rescore).
rescore: {top: 10, runs: 10}

# Beyond the paper: the flat problem with three of the gait's fixed genes freed (the knee's and
# the hip roll's second-half amplitudes Cb and Eb, and the hip pitch phase th), started at the
# CMA-ES flat best (results/reference/flat/cmaes_flat, 248.8). 13 free genes; physics unchanged.
# Run: bin/study run configs/experiments/flat/cmaes_flat_free.yaml
study: cmaes_flat_free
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
  genome:                 # fixed at 0 in the paper
    - {name: Cb, lower: 0.0, upper: 1.0}    # knee amplitude, second half-cycle
    - {name: Eb, lower: 0.0, upper: 0.5}    # hip roll amplitude, second half-cycle
    - {name: th, lower: 0.0, upper: 0.5}    # hip pitch phase (cycles)
optimizer:
  name: cmaes
  start: results/reference/flat/cmaes_flat   # its best.yaml (Cb = Eb = th = 0): the initial mean
  params: {sigma0: 0.1}   # a local search (0.3 = the default, global)
budget:
  max_evaluations: 2000
# After the run: re-walk the 10 best evaluations 10 times on unseen seeds (study rescore).
rescore: {top: 10, runs: 10}

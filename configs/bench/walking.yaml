# The optimizers on the paper's flat-floor walking problem
# (configs/experiments/paper/paper_flat_simbody.yaml's problem): 3 seeds x 2,550 evaluations (the
# paper GA's budget: 150 + 20 x 120) per run.
#   study bench configs/bench/walking.yaml --threads 0
# Long: 6 optimizers x 3 seeds x 2,550 evaluations = 45,900 walking evaluations (3 episodes of
# up to 15 s each): at the 2-4 evaluations/s a core manages, about 3-6 hours on 2 cores.
# Check the config without running it: study bench configs/bench/walking.yaml --dry-run
bench: walking
seeds: 3
budget:
  max_evaluations: 2550
optimizers:
  - label: ga_paper
    name: ga
    params:                 # the paper flat study's GA, minus its convergence stop,
      population: 150       # so every optimizer gets the same budget
      replacement: 0.8
      crossover_probability: 0.9
      blx_alpha: 0.5
      bound_handling: none
      mutation_probability: 0.05
      mutation_stddev: 1.0
      selection: roulette
      scaling_multiplier: 1.2
  - name: cmaes
    params: {restarts: bipop}
  - name: random
  - name: nlopt:LN_BOBYQA
    params: {initial_x: random}
  - name: nlopt:GN_CRS2_LM
  - name: nlopt:GN_ESCH
problems:
  - label: walking_flat
    type: walking
    env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
    runs: 3                 # fitness = mean equation-5 score of 3 episodes
    terrain: {type: flat}
    episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
    # Maximised: a run succeeds once its best score is >= the target. 150 is a straight walk of
    # about 4.5 m in 15 s without a fall (1 + 15 + 10 D + 20 dx); the paper's best (8.1 m)
    # scores about 260.
    target: 150

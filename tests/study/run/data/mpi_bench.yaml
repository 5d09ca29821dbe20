# The MPI tests' bench: whole runs go to the ranks; runs.csv and traces.csv must match threads.
bench: mpi_bench
seeds: 3
budget:
  max_evaluations: 300
optimizers:
  - name: cmaes
    params: {initial_mean: random}
  - name: random
problems:
  - {type: rastrigin, dimension: 4, noise_stddev: 0.1, target: 1.0}

# The MPI tests' walking study: short episodes, a few generations, a rescore, so every layout
# (threads, ranks, ranks x threads) is compared on the real simulator in seconds.
study: mpi_walking
seed: 5
threads: 1
problem:
  type: walking
  runs: 2
  terrain: {type: flat}
  episode: {time_limit: 1.5}
optimizer:
  name: cmaes
  params: {popsize: 6}
budget:
  max_evaluations: 36
rescore: {top: 2, runs: 3}

# A short walking study to try the pipeline: under a minute on 2 cores.
#   bin/study run configs/demo.yaml && bin/study replay results/demo && bin/study plot results/demo
# CMA-ES, because it finds a walking gait in a few hundred evaluations where the paper's GA
# needs thousands (docs/results/).
study: demo
seed: 1
threads: 0
problem:
  type: walking
  runs: 1
  terrain: {type: flat}
  episode: {control_tick: 0.025, time_limit: 10.0}
optimizer:
  name: cmaes
  params: {restarts: bipop}
budget:
  max_evaluations: 400
# After the run: re-walk the 3 best evaluations 3 times on unseen seeds (study rescore).
rescore: {top: 3, runs: 3}

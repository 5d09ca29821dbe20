# A short walking study to try the pipeline: a few minutes on 2 cores.
#   bin/study run configs/demo.yaml && bin/study check results/demo --long-runs 0
study: demo
seed: 1
threads: 0
problem:
  type: walking
  runs: 1
  terrain: {type: flat}
  episode: {control_tick: 0.025, time_limit: 5.0}
optimizer:
  name: ga
  params: {population: 20, replacement: 0.8}
budget:
  max_generations: 4      # 20 + 4 * 16 = 84 evaluations at most

# The fault harness's study: a noisy test function on 2 threads, small enough that a run takes
# a few seconds, with a checkpoint every generation so kills land before, during and after
# checkpoint writes.
study: fault
seed: 11
threads: 2
problem: {type: rastrigin, dimension: 6, noise_stddev: 0.01}
optimizer:
  name: cmaes
  params: {popsize: 8}
budget:
  max_generations: 150

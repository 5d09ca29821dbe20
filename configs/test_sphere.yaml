# A fast study on a test function, for tests and for trying the CLI without the simulator.
study: test_sphere
seed: 7
threads: 2
problem: {type: sphere, dimension: 5, noise_stddev: 0.01}
optimizer:
  name: ga
  params: {population: 20, replacement: 0.8, evaluate_copies: true}
budget:
  max_generations: 15

# Tiny bench for the tests: two optimizers, two 2-D functions, two seeds; under a second.
bench: smoke
seeds: 2
budget:
  max_evaluations: 400
optimizers:
  - name: random
  - name: cmaes
problems:
  - {type: sphere, dimension: 2, target: 1.0e-4}
  - {type: rastrigin, dimension: 2, target: 1.0}

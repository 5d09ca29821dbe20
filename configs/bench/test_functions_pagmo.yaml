# pagmo2's algorithms beside the project's GA and CMA-ES on the four 10-D test functions of
# configs/bench/test_functions.yaml (same seeds, budget and targets, so its table compares):
#   study bench configs/bench/test_functions_pagmo.yaml --threads 2
# docs/benchmarks.md, "pagmo2's algorithms", has the table. As in test_functions.yaml every run
# goes to the full budget: pagmo's own convergence tests (ftol, xtol, compass_search's
# stop_range) are turned off, and random search is the baseline of the cost per evaluation.
bench: test_functions_pagmo
seeds: 10
budget:
  max_evaluations: 10000
optimizers:
  - name: ga
  - name: cmaes
    params: {initial_mean: random}
  - name: random
  - name: pagmo:de
    params: {ftol: 0, xtol: 0}
  - name: pagmo:sade
    params: {ftol: 0, xtol: 0}
  - name: pagmo:de1220
    params: {ftol: 0, xtol: 0}
  - name: pagmo:pso
  - name: pagmo:pso_gen
  - name: pagmo:sga
  - name: pagmo:gwo
  - name: pagmo:bee_colony
  - name: pagmo:cmaes
    params: {ftol: 0, xtol: 0}
  - name: pagmo:xnes
    params: {ftol: 0, xtol: 0}
  - name: pagmo:sea
  - name: pagmo:ihs
  - name: pagmo:simulated_annealing
  - name: pagmo:compass_search
    params: {stop_range: 0}
  - name: pagmo:gaco
problems:
  - {type: sphere, dimension: 10, target: 1.0e-8}
  - {type: ellipsoid, dimension: 10, target: 1.0e-8}
  - {type: rosenbrock, dimension: 10, target: 1.0e-8}
  - {type: rastrigin, dimension: 10, target: 1.0e-2}

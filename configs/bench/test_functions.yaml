# Every optimizer on four 10-D test functions: 10 seeds x 10,000 evaluations per run.
#   study bench configs/bench/test_functions.yaml --threads 2
# Runs go to the full budget (best fitness at the budget is comparable); the target only marks
# when a run first reached it (evals_to_target, aRT, ECDF). docs/benchmarks.md has the table.
#
# The functions are not shifted, so sphere, ellipsoid and rastrigin have their minimum at the
# centre of the box. Every method that would start there (the local NLopt methods, Ceres,
# CMA-ES, and the NLopt globals that seed their population with x0) starts at a random point
# instead, and DIRECT (whose first sample is the centre) is left out.
bench: test_functions
seeds: 10
budget:
  max_evaluations: 10000
optimizers:
  - name: ga                      # the paper's GA (GAlib defaults: pop 150, BLX-0.5, ...)
  - name: cmaes
    params: {initial_mean: random}
  - label: cmaes_bipop
    name: cmaes
    params: {initial_mean: random, restarts: bipop}
  - name: random
  - name: nlopt:LN_BOBYQA
    params: {initial_x: random}
  - name: nlopt:LN_NELDERMEAD
    params: {initial_x: random}
  - name: nlopt:LN_SBPLX
    params: {initial_x: random}
  - name: nlopt:GN_CRS2_LM
    params: {initial_x: random}
  - name: nlopt:GN_ISRES
    params: {initial_x: random}
  - name: nlopt:GN_ESCH
    params: {initial_x: random}
  - name: ceres:lsq
    params: {initial_x: random}
  - name: ceres:lbfgs
    params: {initial_x: random}
problems:
  - {type: sphere, dimension: 10, target: 1.0e-8}
  - {type: ellipsoid, dimension: 10, target: 1.0e-8}
  - {type: rosenbrock, dimension: 10, target: 1.0e-8}
  - {type: rastrigin, dimension: 10, target: 1.0e-2}

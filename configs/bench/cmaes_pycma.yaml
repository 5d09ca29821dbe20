# CMA-ES against pycma 4.4.0's defaults on its own setting: 10-D Rosenbrock from x0 = 0.1 in
# every coordinate, sigma0 = 0.3, lambda 10 (4 + floor(3 ln n)), to f < 1e-8, 40 seeds.
#   study bench configs/bench/cmaes_pycma.yaml --threads 2
# walkopt's sigma0 is relative to each coordinate's range: Rosenbrock's box is [-5, 10], so
# 0.3 / 15 = 0.02. The box is far from the search path; bound handling is off, as in pycma.
# docs/benchmarks/cmaes-vs-pycma.md has the table.
bench: cmaes_pycma
seeds: 40
budget:
  max_evaluations: 100000
  stop_at_target: true
optimizers:
  - label: cmaes_active
    name: cmaes
    params: {sigma0: 0.02, bound_handling: none}
  - label: cmaes_passive
    name: cmaes
    params: {sigma0: 0.02, bound_handling: none, active: false}
problems:
  - type: rosenbrock
    dimension: 10
    target: 1.0e-8
    start: [0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]

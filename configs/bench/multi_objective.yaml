# pagmo2's multi-objective algorithms on the standard test problems whose fronts are known, at
# a fixed budget; the table is the final non-dominated set's hypervolume against (1.1, ..., 1.1)
# beside the true front's:
#   study bench configs/bench/multi_objective.yaml --threads 2
# docs/benchmarks.md, "Multi-objective: hypervolume at budget", has the table.
bench: multi_objective
seeds: 10
budget:
  max_evaluations: 10000
optimizers:
  - name: pagmo:nsga2
  - name: pagmo:moead
    params: {population: 45}  # its grid of weights needs C(H + m - 1, m - 1) members: 45 fits 2 and 3
  - name: pagmo:nspso
  - name: pagmo:maco
problems:
  - {type: zdt1, dimension: 30}
  - {type: zdt2, dimension: 30}
  - {type: zdt3, dimension: 30}
  - {type: dtlz2, dimension: 12, objectives: 3}

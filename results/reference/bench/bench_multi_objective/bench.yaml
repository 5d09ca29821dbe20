bench: multi_objective
seeds: 10
budget:
  max_evaluations: 10000
optimizers:
  - name: pagmo:nsga2
  - name: pagmo:moead
    params: {population: 45}
  - name: pagmo:nspso
  - name: pagmo:maco
problems:
  - {type: zdt1, dimension: 30}
  - {type: zdt2, dimension: 30}
  - {type: zdt3, dimension: 30}
  - {type: dtlz2, dimension: 12, objectives: 3}

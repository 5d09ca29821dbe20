# A multi-objective study on ZDT1 (30-D), whose true front f2 = 1 - sqrt(f1) has hypervolume
# 0.87667 against (1.1, 1.1):
#   bin/study run configs/zdt1_nsga2.yaml && bin/study plot results/zdt1_nsga2
# docs/study.md, "Multi-objective studies", lists the files it writes.
study: zdt1_nsga2
seed: 1
problem: {type: zdt1, dimension: 30, reference_point: [1.1, 1.1]}
optimizer: {name: 'pagmo:nsga2', params: {population: 100}}
budget: {max_evaluations: 10000}

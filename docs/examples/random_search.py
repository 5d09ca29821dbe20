"""Random search over the paper's gait genome, stepping the environment from Python.

  PYTHONPATH=build/python /usr/bin/python3 docs/examples/random_search.py
"""
import numpy as np
import walkopt

env = walkopt.WalkingEnv(episode={"time_limit": 5.0})
genome = walkopt.WalkingProblem()  # the genome's bounds and fixed genes
rng = np.random.default_rng(0)
best_score, best_x = -np.inf, None
for i in range(100):
    x = rng.uniform(genome.lower, genome.upper)
    info = walkopt.run_gait_episode(env, genome.expand(x), seed=i)
    if info["score"] > best_score:
        best_score, best_x = info["score"], x
print(f"best score {best_score:.2f}:", dict(zip(genome.variable_names, best_x.round(3))))

"""The paper's GA on Simbody (configs/experiments/paper/paper_flat_simbody.yaml) driven from
Python, then the same study run by the CLI: both find the same best for the same seed,
evaluation seeds and budget.

  PYTHONPATH=build/python /usr/bin/python3 docs/examples/paper_ga.py [--evaluations 300]

The full study is `--evaluations 2550`. Both evaluate each generation on all cores
(`threads=0`, the config's `threads: 0`).
"""
import argparse
import json
import os
import tempfile
import time

import walkopt
from walkopt import _build_info

parser = argparse.ArgumentParser()
parser.add_argument("--evaluations", type=int, default=300)
args = parser.parse_args()

config = walkopt.load_yaml(
    os.path.join(_build_info.SOURCE_DIR, "configs", "experiments", "paper", "paper_flat_simbody.yaml"))
problem = walkopt.WalkingProblem(config["problem"])
params = config["optimizer"]["params"]

start = time.perf_counter()
result = walkopt.minimize(problem, optimizer="ga", seed=config["seed"], threads=0,
                          max_evaluations=args.evaluations, **params)
print(f"Python: best score {-result.fbest:.4f} after {result.evaluations} evaluations "
      f"({time.perf_counter() - start:.0f} s)")

with tempfile.TemporaryDirectory() as tmp:
    study = dict(config, study="paper_flat_python", budget={"max_evaluations": args.evaluations})
    study.pop("rescore")
    path = os.path.join(tmp, "study.yaml")
    with open(path, "w") as f:
        json.dump(study, f)  # JSON is YAML
    start = time.perf_counter()
    cli = walkopt.run_study(path, out=os.path.join(tmp, "out"))
    best = cli["summary"]["best"]["fitness"]
    print(f"CLI:    best score {best:.4f} ({time.perf_counter() - start:.0f} s)")
print("same best" if best == -result.fbest else "DIFFERENT best")

"""Overhead of a step through the Python binding against the C++ step, on the same gait.

Both sides run the same episodes (same gait, settings and seeds, checked to score the same):
C++ with WalkingProblem.run_episode (gait and env stepped in C++, one call per episode), Python
with walkopt.run_gait_episode (gait targets and env.step called from Python every 25 ms tick).
The runs are interleaved so a busy machine slows both alike.

  PYTHONPATH=build/python /usr/bin/python3 python/bench/step_overhead.py [--physics default]
"""

import argparse
import os
import time

import walkopt
from walkopt import _build_info

PHYSICS = {
    "individual": {},  # as the individual file pins it
    "default": {"env": {"servo_solve": "coupled", "integrator": {"step": 0.001}}},
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--individual", default=os.path.join(
        _build_info.SOURCE_DIR, "configs", "individuals", "cmaes_flat_robust.yaml"))
    parser.add_argument("--episodes", type=int, default=6)
    parser.add_argument("--physics", choices=sorted(PHYSICS), default="individual")
    args = parser.parse_args()

    genes = walkopt.load_yaml(args.individual)["genes"]
    overrides = PHYSICS[args.physics]
    env = walkopt.WalkingEnv(args.individual, **overrides)
    problem = walkopt.WalkingProblem(args.individual, **overrides)
    tick = env.control_tick
    problem.run_episode(genes, 1)  # builds its Simbody system outside the timing
    walkopt.run_gait_episode(env, genes, 1)

    cpp_s = py_s = 0.0
    cpp_ticks = py_ticks = 0
    for episode in range(args.episodes):
        seed = 100 + episode
        start = time.perf_counter()
        run = problem.run_episode(genes, seed)
        cpp_s += time.perf_counter() - start
        cpp_ticks += round(run.duration_s / tick)
        start = time.perf_counter()
        info = walkopt.run_gait_episode(env, genes, seed)
        py_s += time.perf_counter() - start
        py_ticks += info["ticks"]
        if info["score"] != run.score:
            raise SystemExit(f"seed {seed}: Python scored {info['score']}, C++ {run.score}")
    cpp_rate, py_rate = cpp_ticks / cpp_s, py_ticks / py_s
    print(f"individual   {os.path.relpath(args.individual, _build_info.SOURCE_DIR)}")
    print(f"physics      {args.physics}: {env.settings['env']}")
    print(f"episodes     {args.episodes}, {cpp_ticks} ticks of {tick * 1000:g} ms each side")
    print(f"C++          {cpp_rate:8.1f} steps/s  ({1e6 / cpp_rate:7.1f} us/step)")
    print(f"Python       {py_rate:8.1f} steps/s  ({1e6 / py_rate:7.1f} us/step)")
    print(f"overhead     {100 * (cpp_rate / py_rate - 1):+.2f}%  "
          f"({1e6 / py_rate - 1e6 / cpp_rate:+.1f} us/step)")


if __name__ == "__main__":
    main()

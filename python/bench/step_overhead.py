"""Overhead of a step through the Python binding against the C++ step, on the same gait.

Three ways to run the same episodes (same gait, settings and seeds, checked to score the
same), interleaved so a busy machine slows them alike:
  C++           WalkingProblem.run_episode: gait and env stepped in C++, one call an episode;
  Python step   env.step() from Python with the actions the gait made (the binding alone);
  Python gait   walkopt.run_gait_episode: the gait called and env.step() from Python every
                25 ms tick, as a Python controller would;
  C++ again     a second C++ problem instance: how far two identical C++ runs differ here.
Each is timed in CPU time of the one thread that runs them (descheduling on a shared machine
does not count); an overhead is the median over episodes of the per-episode time ratio.
Also timed on their own: env.step on a finished episode (returns without simulating: the
binding's round trip) and one gait call.

  PYTHONPATH=build/python /usr/bin/python3 python/bench/step_overhead.py [--physics default]
"""

import argparse
import os
import statistics
import time

import numpy as np

import walkopt
from walkopt import _build_info

PHYSICS = {
    "individual": {},  # as the individual file pins it
    "default": {"env": {"servo_solve": "coupled", "integrator": {"step": 0.001}}},
}
CLOCK = time.thread_time


def replay(env, seed, actions):
    env.reset(seed=seed)
    for action in actions:
        info = env.step(action)[4]
    return info


def gait_actions(env, genes, seed):
    controller = walkopt.GaitController(genes, env)
    obs, info = env.reset(seed=seed, options=controller.reset_options())
    controller.start(obs)
    actions, done = [], False
    while not done:
        actions.append(np.array(controller(obs, info)))
        obs, _, terminated, truncated, info = env.step(actions[-1])
        done = terminated or truncated
    return actions


def per_call_us(fn, calls=20000):
    start = CLOCK()
    for _ in range(calls):
        fn()
    return 1e6 * (CLOCK() - start) / calls


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--individual", default=os.path.join(
        _build_info.SOURCE_DIR, "configs", "gaits", "cmaes_flat_robust.yaml"))
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--physics", choices=sorted(PHYSICS), default="individual")
    args = parser.parse_args()

    genes = walkopt.load_yaml(args.individual)["genes"]
    overrides = PHYSICS[args.physics]
    env = walkopt.WalkingEnv(args.individual, **overrides)
    problem = walkopt.WalkingProblem(args.individual, **overrides)
    tick = env.control_tick
    again = walkopt.WalkingProblem(args.individual, **overrides)
    problem.run_episode(genes, 1)  # builds its Simbody system outside the timing
    again.run_episode(genes, 1)

    times = {"C++": [], "Python step": [], "Python gait": [], "C++ again": []}
    ticks = 0
    for episode in range(args.episodes):
        seed = 100 + episode
        actions = gait_actions(env, genes, seed)
        start = CLOCK()
        run = problem.run_episode(genes, seed)
        times["C++"].append(CLOCK() - start)
        start = CLOCK()
        stepped = replay(env, seed, actions)
        times["Python step"].append(CLOCK() - start)
        start = CLOCK()
        walked = walkopt.run_gait_episode(env, genes, seed)
        times["Python gait"].append(CLOCK() - start)
        start = CLOCK()
        again.run_episode(genes, seed)
        times["C++ again"].append(CLOCK() - start)
        if not run.score == stepped["score"] == walked["score"]:
            raise SystemExit(f"seed {seed}: scores differ: C++ {run.score}, Python "
                             f"{stepped['score']} / {walked['score']}")
        ticks += walked["ticks"]

    print(f"individual   {os.path.relpath(args.individual, _build_info.SOURCE_DIR)}")
    print(f"physics      {args.physics}: {env.settings['env']}")
    print(f"episodes     {args.episodes}, {ticks} ticks of {tick * 1000:g} ms each way")
    cpp = times["C++"]
    cpp_us = 1e6 * sum(cpp) / ticks
    for name, t in times.items():
        us = 1e6 * sum(t) / ticks
        line = f"{name:12} {1e6 / us:7.1f} steps/s ({us:6.1f} us/step)"
        if name != "C++":
            ratios = [a / b - 1 for a, b in zip(t, cpp)]
            line += (f"  overhead {100 * statistics.median(ratios):+5.1f}% median "
                     f"[{100 * min(ratios):+.1f}%, {100 * max(ratios):+.1f}%]")
        print(line)
    action = env.action_space.low.copy()
    round_trip = per_call_us(lambda: env.step(action))  # the episode above has ended
    gait = walkopt.SinusoidGait(genes, tick)
    gait_call = per_call_us(lambda: gait.next_targets(0.1, 0.0, 0.0))
    print(f"per call     env.step round trip {round_trip:.2f} us, gait call {gait_call:.2f} us: "
          f"{100 * (round_trip + gait_call) / cpp_us:.2f}% of a C++ step")


if __name__ == "__main__":
    main()

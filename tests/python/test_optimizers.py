"""Every registered optimizer through pycma's ask/tell, minimize() and state save/load."""

import json
import os
import subprocess

import numpy as np
import pytest

import walkopt


def study_optimize(problem, dim, optimizer, seed, max_evals, params="{}"):
    """`study optimize ... --json` of the built CLI."""
    out = subprocess.run(
        [os.environ["WALKOPT_STUDY"], "optimize", "--problem", problem, "--dim", str(dim),
         "--optimizer", optimizer, "--seed", str(seed), "--max-evals", str(max_evals),
         "--params", params, "--json"],
        check=True, stdout=subprocess.PIPE, text=True).stdout
    return json.loads(out)


def test_cmaes_minimize_reaches_the_optimum():
    rosen = walkopt.test_function("rosenbrock", 4)
    result = walkopt.minimize(rosen, optimizer="cmaes", seed=2, max_evaluations=20000,
                              target=1e-10)
    assert result.stop_reason == "target_reached"
    assert result.fbest <= 1e-10
    np.testing.assert_allclose(result.xbest, np.ones(4), atol=1e-4)
    # A plain Python callable works the same (test functions ignore the seed).
    again = walkopt.minimize(lambda x: float(np.sum((np.asarray(x) - 0.5) ** 2)),
                             [-5] * 3, [5] * 3, "cmaes", seed=1, max_evaluations=5000,
                             target=1e-12)
    np.testing.assert_allclose(again.xbest, 0.5, atol=1e-5)


def test_problem_batches_on_threads_give_the_same_run():
    noisy = walkopt.test_function("rastrigin", 4, noise_stddev=0.5)
    runs = [walkopt.minimize(noisy, optimizer="cmaes", seed=4, max_evaluations=400,
                             threads=threads) for threads in (1, 3, 0)]
    for r in runs[1:]:
        assert np.array_equal(r.xbest, runs[0].xbest) and r.fbest == runs[0].fbest
        assert r.evaluations == runs[0].evaluations == 400
    with pytest.raises(ValueError, match="threads"):
        walkopt.minimize(noisy, max_evaluations=10, threads=-1)


@pytest.mark.parametrize("name,params", [
    ("cmaes", "{}"), ("ga", '{"population": 30}'), ("random", "{}"),
    ("nlopt:LN_BOBYQA", "{}"), ("nlopt:GN_CRS2_LM", "{}"), ("ceres:lbfgs", "{}"),
])
def test_same_best_as_study_optimize(name, params):
    cli = study_optimize("rosenbrock", 3, name, 5, 600, params)
    py = walkopt.minimize(walkopt.test_function("rosenbrock", 3), optimizer=name, seed=5,
                          max_evaluations=600, **json.loads(params))
    assert py.fbest == cli["best"]["fitness"]
    assert py.xbest.tolist() == cli["best"]["x"]
    assert py.evaluations == cli["evaluations"]
    assert py.stop_reason == cli["stop_reason"]


def test_every_registered_optimizer_asks_and_tells():
    sphere = walkopt.test_function("sphere", 2)
    for name in walkopt.optimizer_names():
        if walkopt._walkopt.is_multi_objective_optimizer(name):
            with pytest.raises(ValueError, match="at least 2 objectives"):
                walkopt.make_optimizer(name, sphere.lower, sphere.upper, seed=3)
            continue
        opt = walkopt.make_optimizer(name, sphere.lower, sphere.upper, seed=3,
                                     max_evaluations=60)
        for _ in range(3):
            if opt.stop():
                break
            xs = opt.ask()
            if not xs:
                break
            assert all(isinstance(x, np.ndarray) and x.shape == (2,) for x in xs), name
            opt.tell(xs, [sphere(x).fitness for x in xs])
        r = opt.result
        assert r.evaluations > 0 and r.xbest.shape == (2,), name
        assert r.fbest == pytest.approx(sphere(r.xbest).fitness), name


@pytest.mark.parametrize("name", ["cmaes", "ga", "turbo", "nlopt:LN_SBPLX", "ceres:lsq"])
def test_state_save_load_resumes_identically(name, tmp_path):
    f = walkopt.test_function("ellipsoid", 3)
    kwargs = {"max_evaluations": 200}
    if name == "turbo":
        kwargs["initial_points"] = 6

    def run(opt, rounds):
        trace = []
        for _ in range(rounds):
            xs = opt.ask()
            if not xs or opt.stop():
                break
            fs = [f(x).fitness for x in xs]
            opt.tell(xs, fs)
            trace.append((np.array(xs), fs))
        return trace

    straight = walkopt.make_optimizer(name, f.lower, f.upper, seed=8, **kwargs)
    expected = run(straight, 8)
    first = walkopt.make_optimizer(name, f.lower, f.upper, seed=8, **kwargs)
    head = run(first, 4)
    path = tmp_path / "state.json"
    first.save(path)
    resumed = walkopt.Optimizer.load(path)
    tail = run(resumed, 4)
    got = head + tail
    assert len(got) == len(expected)
    for (xa, fa), (xb, fb) in zip(got, expected):
        assert np.array_equal(xa, xb) and fa == fb
    assert resumed.result.fbest == straight.result.fbest
    assert resumed.evaluations == straight.evaluations


def test_bad_arguments_name_the_argument():
    lo, hi = [-1.0, -1.0], [1.0, 1.0]
    with pytest.raises(ValueError, match="name.*unknown optimizer"):
        walkopt.make_optimizer("cmaez", lo, hi)
    with pytest.raises(ValueError, match="popsize"):
        walkopt.make_optimizer("cmaes", lo, hi, popsize=-3)
    with pytest.raises(ValueError, match="popsiz"):
        walkopt.make_optimizer("cmaes", lo, hi, popsiz=10)
    with pytest.raises(ValueError, match="upper"):
        walkopt.make_optimizer("cmaes", lo, [1.0])
    with pytest.raises(ValueError, match="lower/upper"):
        walkopt.make_optimizer("cmaes", [1.0, 1.0], [0.0, 0.0])
    with pytest.raises(TypeError, match="seed"):
        walkopt.make_optimizer("cmaes", lo, hi, seed="one")
    with pytest.raises(TypeError, match="name"):
        walkopt.make_optimizer(3, lo, hi)
    opt = walkopt.make_optimizer("cmaes", lo, hi)
    xs = opt.ask()
    with pytest.raises(ValueError, match="values"):
        opt.tell(xs, [0.0])
    with pytest.raises(ValueError, match=r"solutions\[i\]"):
        opt.tell([[0.0, 0.0, 0.0]], [0.0])
    loop = walkopt.make_optimizer("nlopt:LN_BOBYQA", lo, hi, max_evaluations=10)
    loop.ask()
    with pytest.raises(ValueError, match="exactly the points it asked"):
        loop.tell([[0.5, 0.5]], [1.0])
    with pytest.raises(ValueError, match="state"):
        walkopt.Optimizer.load_state('{"name": "cmaes"}')
    with pytest.raises(ValueError, match="max_evaluations"):
        walkopt.minimize(lambda x: 0.0, lo, hi)
    with pytest.raises(TypeError, match="f"):
        walkopt.minimize(None, lo, hi, max_evaluations=10)
    # An exception in the objective propagates as itself; the interpreter lives on.
    with pytest.raises(ZeroDivisionError):
        walkopt.minimize(lambda x: 1 / 0, lo, hi, "nlopt:LN_BOBYQA", max_evaluations=10)


def test_callback_stops_and_target_is_in_the_problems_units():
    sphere = walkopt.test_function("sphere", 3)
    seen = []
    r = walkopt.minimize(sphere, optimizer="cmaes", seed=1, max_evaluations=1000,
                         callback=lambda opt: seen.append(opt.evaluations) or len(seen) == 3)
    assert r.stop_reason == "stopped_by_caller" and r.evaluations == seen[-1] and len(seen) == 3
    walking = walkopt.WalkingProblem(runs=1, episode={"time_limit": 0.5})
    # Equation 5 is 1 + non-negative terms, so any gait reaches a target score of 1 (a
    # maximised fitness, negated inside) in the first batch.
    r = walkopt.minimize(walking, optimizer="random", seed=1, max_evaluations=50, target=1.0,
                         batch_size=5)
    assert r.stop_reason == "target_reached" and r.evaluations == 5 and -r.fbest >= 1.0

"""The walking problem and the test functions as callables: problem(x, seed) -> record."""

import numbers

from . import _walkopt
from ._config import config_text

Problem = _walkopt.Problem
EvaluationRecord = _walkopt.EvaluationRecord
RunRecord = _walkopt.RunRecord
derive_seed = _walkopt.derive_seed


def test_problem_names():
    """sphere, ellipsoid, rosenbrock, rastrigin, ackley, griewank, schwefel, styblinski_tang."""
    return list(_walkopt.test_problem_names())


def test_function(name, dimension, noise_stddev=0.0):
    """A test function (problems/test_functions.h), with seeded additive noise if asked."""
    if not isinstance(name, str):
        raise TypeError(f"name: expected a str, got {type(name).__name__}")
    names = test_problem_names()
    if name not in names:
        raise ValueError(f"name: unknown test function {name!r}; known: {', '.join(names)}")
    if isinstance(dimension, bool) or not isinstance(dimension, numbers.Integral):
        raise TypeError(f"dimension: expected an integer, got {type(dimension).__name__}")
    if dimension < 1:
        raise ValueError(f"dimension: must be >= 1, got {dimension}")
    if not isinstance(noise_stddev, numbers.Real) or not noise_stddev >= 0:
        raise ValueError(f"noise_stddev: must be a number >= 0, got {noise_stddev!r}")
    return _walkopt.test_function(name, int(dimension), float(noise_stddev))


def WalkingProblem(config=None, **overrides):  # noqa: N802 (a factory named as its type)
    """The walking-gait problem (problems/walking_problem.h): genome -> sinusoid gait ->
    `runs` episodes -> mean equation-5 score, maximised. config as for WalkingEnv, plus
    `runs` and `genome`; a study or individual file is read by its `problem:` mapping."""
    text, source, settings = config_text(config, overrides)
    return _walkopt.walking_problem(text, source, settings)

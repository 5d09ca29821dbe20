"""Every registered optimizer with pycma's ask/tell, and minimize() written once over them."""

import collections
import json
import math
import numbers
import os
import tempfile

import numpy as np

from . import _walkopt
from .env import check_seed

Result = collections.namedtuple(
    "Result", "xbest fbest evaluations iterations stop_reason message"
)
Result.__doc__ = "The best point and value told so far, counters, and why the run stopped."


def optimizer_names():
    """ga, cmaes, turbo, random, nlopt:..., ceres:lsq, ceres:lbfgs."""
    return list(_walkopt.optimizer_names())


def _vector(value, name, size=None):
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise TypeError(f"{name}: expected a sequence of numbers ({e})") from None
    if a.ndim != 1 or (size is not None and a.shape[0] != size):
        want = f"({size},)" if size is not None else "a 1-D sequence"
        raise ValueError(f"{name}: expected shape {want}, got {a.shape}")
    return a


def _count(value, name):
    if value is None:
        return 0
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < 0:
        raise ValueError(f"{name}: expected a non-negative integer, got {value!r}")
    return int(value)


class Optimizer:
    """pycma's shape: ask() -> list of points, tell(points, values), stop(), result.
    Values are minimised. Make one with make_optimizer()."""

    def __init__(self, core):
        self._core = core
        state = json.loads(core.save_state())
        self.lower = np.asarray(state["bounds"]["lower"], dtype=np.float64)
        self.upper = np.asarray(state["bounds"]["upper"], dtype=np.float64)

    name = property(lambda self: self._core.name)
    dimension = property(lambda self: self.lower.shape[0])
    evaluations = property(lambda self: self._core.evaluations)
    iterations = property(lambda self: self._core.generations)
    owns_loop = property(
        lambda self: self._core.owns_loop,
        doc="NLopt and Ceres: the library runs its loop on a thread, ask() hands out the "
        "batch it waits on, tell() must answer exactly that batch",
    )

    def ask(self, number=None):
        """Candidates to evaluate next (at most `number` of them for ask/tell optimizers;
        a loop-owning optimizer hands out the batch its library waits on). Empty once a
        loop-owning optimizer has finished."""
        if number is None:
            return self._core.ask()
        return self._core.ask(max(1, _count(number, "number")))

    def tell(self, solutions, values):
        """Reports the objective values (minimised; NaN counts as +inf) of `solutions`."""
        xs = [_vector(x, "solutions[i]", self.dimension).tolist() for x in solutions]
        fs = _vector(values, "values", len(xs)).tolist()
        self._core.tell(xs, fs)

    def stop(self):
        """{} while running, else {reason: message}, e.g. {"converged": "tolfun"}."""
        reason = self._core.stop_reason()
        return {} if reason == "running" else {reason: self._core.stop_message()}

    @property
    def result(self):
        reason = self._core.stop_reason()
        return Result(
            xbest=self._core.best_x(),
            fbest=self._core.best_objective(),
            evaluations=self._core.evaluations,
            iterations=self._core.generations,
            stop_reason=reason,
            message=self._core.stop_message(),
        )

    def save_state(self):
        """The full state (random generator included) as JSON text."""
        return self._core.save_state()

    @classmethod
    def load_state(cls, state):
        """An optimizer that continues exactly where save_state() left off."""
        if not isinstance(state, str):
            raise TypeError(f"state: expected JSON text, got {type(state).__name__}")
        return cls(_walkopt.AskTell.from_state(state))

    def save(self, path):
        """Writes save_state() to `path` atomically (a crash leaves the old file)."""
        folder = os.path.dirname(os.path.abspath(path))
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".state-")
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(self.save_state())
        os.replace(tmp, path)

    @classmethod
    def load(cls, path):
        with open(path, encoding="utf-8") as f:
            return cls.load_state(f.read())


def make_optimizer(name, lower, upper, seed=0, *, x0=None, max_evaluations=None,
                   max_generations=None, target=None, **params):
    """A registered optimizer over the box [lower, upper] with all randomness from `seed`.
    `params` are the optimizer's own (docs/optimizers.md), checked by it. x0 is a warm
    start. The budget matters only to loop-owning optimizers (NLopt, Ceres), whose library
    is handed it as `study optimize` hands it; ask/tell ones are stopped by their caller."""
    if not isinstance(name, str):
        raise TypeError(f"name: expected a str, got {type(name).__name__}")
    lower = _vector(lower, "lower")
    upper = _vector(upper, "upper", lower.shape[0])
    seed = check_seed(seed)
    start = None if x0 is None else _vector(x0, "x0", lower.shape[0]).tolist()
    if target is not None and not isinstance(target, numbers.Real):
        raise TypeError(f"target: expected a number, got {type(target).__name__}")
    try:
        params_json = json.dumps(params, allow_nan=False)
    except (TypeError, ValueError) as e:
        raise TypeError(f"params: not plain numbers, strings and booleans ({e})") from None
    core = _walkopt.AskTell(
        name, lower.tolist(), upper.tolist(), seed, params_json, start,
        _count(max_evaluations, "max_evaluations"), _count(max_generations, "max_generations"),
        None if target is None else float(target),
    )
    return Optimizer(core)


def _objective(f, seed, threads):
    """(evaluate(xs, first_index) -> values, lower, upper) for a callable or a Problem."""
    if isinstance(f, _walkopt.Problem):
        # As a study evaluates: evaluation i of a run with seed s gets DeriveSeed(s, i), on
        # `threads` clones of the problem (the GIL released), whatever the thread count.
        evaluator = _walkopt.BatchEvaluator(f, _count(threads, "threads"))

        def evaluate(xs, first):
            seeds = [_walkopt.derive_seed(seed, first + i) for i in range(len(xs))]
            return evaluator.objectives(xs, seeds)

        return evaluate, f.lower, f.upper
    if not callable(f):
        raise TypeError(f"f: expected a callable or a walkopt Problem, got {type(f).__name__}")

    def evaluate(xs, first):
        return [float(f(x)) for x in xs]

    return evaluate, None, None


def minimize(f, lower=None, upper=None, optimizer="cmaes", seed=0, *, max_evaluations=None,
             max_generations=None, target=None, x0=None, callback=None, threads=1, **params):
    """Minimises f(x) over [lower, upper] with any registered optimizer; the loop of
    RunAskTell (optimizers/optimizer.h), so a walkopt Problem (bounds default to its own)
    gives the best `study optimize` gives for the same seed; a Problem's batches are
    evaluated on `threads` threads (0: all cores) with the same results. At least one of
    max_evaluations and max_generations is required. callback(opt) after every tell may
    return True to stop. Returns a Result."""
    evaluate, problem_lower, problem_upper = _objective(f, check_seed(seed), threads)
    lower = problem_lower if lower is None else lower
    upper = problem_upper if upper is None else upper
    if lower is None or upper is None:
        raise TypeError("lower, upper: required unless f is a walkopt Problem")
    max_evaluations = _count(max_evaluations, "max_evaluations")
    max_generations = _count(max_generations, "max_generations")
    if not max_evaluations and not max_generations:
        raise ValueError("max_evaluations: give a budget (or max_generations)")
    if isinstance(f, _walkopt.Problem) and target is not None and f.sense == "maximize":
        target = -target  # the problem's units: a score to reach
    opt = make_optimizer(optimizer, lower, upper, seed, x0=x0, max_evaluations=max_evaluations,
                         max_generations=max_generations, target=target, **params)

    def finish(reason, message=""):
        r = opt.result
        return r._replace(stop_reason=reason, message=message)

    while True:
        if target is not None and opt.evaluations > 0 and opt.result.fbest <= target:
            return finish("target_reached")
        if max_evaluations and opt.evaluations >= max_evaluations:
            return finish("max_evaluations")
        if max_generations and opt.iterations >= max_generations:
            return finish("max_generations")
        own = opt.stop()
        if own:
            reason, message = next(iter(own.items()))
            return finish(reason, message)
        left = max_evaluations - opt.evaluations if max_evaluations else None
        xs = opt.ask(left)
        if not xs:
            return finish("converged", "optimizer asked no candidates")
        fs = evaluate(xs, opt.evaluations)
        fs = [math.inf if math.isnan(v) else v for v in fs]
        opt.tell(xs, fs)
        if callback is not None and callback(opt):
            return finish("stopped_by_caller")

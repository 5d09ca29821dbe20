"""walkopt from Python: the NAO walking environment with Gymnasium's API, its problems as
callables, and every registered optimizer with pycma's ask/tell (docs/python.md)."""

from ._walkopt import ConfigError
from .env import WalkingEnv
from .gait import GaitController, SinusoidGait, run_gait_episode, torso_attitude
from .optimize import Optimizer, Result, make_optimizer, minimize, optimizer_names
from .problems import (
    EvaluationRecord,
    Problem,
    RunRecord,
    WalkingProblem,
    derive_seed,
    test_function,
    test_problem_names,
)
from .study import load_yaml, read_results, run_study

__all__ = [
    "ConfigError",
    "EvaluationRecord",
    "GaitController",
    "SinusoidGait",
    "Optimizer",
    "Problem",
    "Result",
    "RunRecord",
    "WalkingEnv",
    "WalkingProblem",
    "derive_seed",
    "load_yaml",
    "make_optimizer",
    "minimize",
    "optimizer_names",
    "read_results",
    "run_gait_episode",
    "run_study",
    "test_function",
    "test_problem_names",
    "torso_attitude",
]

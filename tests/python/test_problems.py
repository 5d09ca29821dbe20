"""Problems as callables: problem(x, seed) -> EvaluationRecord."""

import numpy as np
import pytest

import walkopt
from conftest import source_path


def test_test_functions_at_their_minimizers():
    for name in walkopt.test_problem_names():
        p = walkopt.test_function(name, 4)
        assert p.dimension == 4 and p.sense == "minimize"
        assert p.lower.shape == p.upper.shape == (4,)
        record = p(p.known_minimizer, 0)
        assert record.fitness == pytest.approx(p.known_optimum, abs=1e-4), name
        assert record.error == "" and record.runs == []
        assert p.objective(p.known_minimizer) == record.fitness
    rosen = walkopt.test_function("rosenbrock", 2)
    assert rosen([0.0, 0.0]).fitness == 1.0
    assert rosen(np.array([1, 1])).fitness == 0.0


def test_noisy_test_function_is_seeded():
    p = walkopt.test_function("sphere", 3, noise_stddev=0.1)
    assert p([0, 0, 0], 5).fitness == p([0, 0, 0], 5).fitness
    assert p([0, 0, 0], 5).fitness != p([0, 0, 0], 6).fitness


def test_walking_problem_record():
    problem = walkopt.WalkingProblem(runs=2, episode={"time_limit": 1.0})
    assert problem.sense == "maximize" and problem.dimension == 10
    assert problem.variable_names[0] == "T"
    x = (problem.lower + problem.upper) / 2
    record = problem(x, 9)
    assert len(record.runs) == 2 and record.error == ""
    assert record.fitness == pytest.approx(np.mean([r.score for r in record.runs]))
    assert record.runs[0].seed != record.runs[1].seed
    assert problem.objective(x, 9) == -record.fitness
    assert problem(x, 9).fitness == record.fitness


def test_walking_problem_objectives():
    problem = walkopt.WalkingProblem(
        runs=2, episode={"time_limit": 1.0}, objectives=["speed", "cost_of_transport", "fall_share"]
    )
    assert problem.objective_names == ["speed", "cost_of_transport", "fall_share"]
    assert problem.objective_senses == ["maximize", "minimize", "minimize"]
    assert problem.sense == "maximize"
    x = (problem.lower + problem.upper) / 2
    record = problem(x, 9)
    assert record.objectives.shape == (3,) and record.fitness == record.objectives[0]
    assert all(r.weight > 40 and r.work_positive > 0 and r.work_negative >= 0 for r in record.runs)
    assert record.objectives[2] == pytest.approx(np.mean([r.fell for r in record.runs]))
    assert problem(x, 9).objectives.tolist() == record.objectives.tolist()
    assert walkopt.test_function("sphere", 2)([0.0, 0.0]).objectives.shape == (0,)
    with pytest.raises(ValueError, match=r"objectives\[1\]: unknown objective 'energy'"):
        walkopt.WalkingProblem(objectives=["speed", "energy"])


def test_walking_problem_from_an_individual_file():
    problem = walkopt.WalkingProblem(source_path("configs", "gaits", "cmaes_flat_robust.yaml"))
    assert problem.runs == 3
    assert problem.settings["env"]["servo_solve"] == "diagonal"


def test_bad_arguments():
    with pytest.raises(ValueError, match="name"):
        walkopt.test_function("rosenbrok", 2)
    with pytest.raises(ValueError, match="dimension"):
        walkopt.test_function("sphere", 0)
    with pytest.raises(TypeError, match="dimension"):
        walkopt.test_function("sphere", 2.5)
    p = walkopt.test_function("sphere", 2)
    with pytest.raises(ValueError, match="x"):
        p([1.0, 2.0, 3.0])
    with pytest.raises(TypeError, match="x"):
        p("ab")
    with pytest.raises(ValueError, match="runs"):
        walkopt.WalkingProblem(runs=0)
    with pytest.raises(ValueError, match=r"genome"):
        walkopt.WalkingProblem(genome=[{"name": "Q", "lower": 0, "upper": 1}])

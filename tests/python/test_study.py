"""run_study and read_results: a study run by the CLI, read back into Python structures."""

import json

import pytest

import walkopt
from conftest import source_path


def test_run_study_and_read_results(tmp_path):
    out = tmp_path / "sphere"
    results = walkopt.run_study(source_path("configs", "test_sphere.yaml"), out=out, threads=1)
    summary = results["summary"]
    assert summary["stop_reason"] == "max_generations"
    rows = results["generations"]
    rows = rows.to_dict("records") if hasattr(rows, "to_dict") else rows
    assert len(rows) == 15
    assert rows[-1]["best_so_far"] == pytest.approx(summary["best"]["fitness"])
    assert results["config"]["study"] == "test_sphere"
    # The same study from Python's own loop: same best (GA, seed 7, same evaluation seeds).
    noisy_sphere = walkopt.test_function("sphere", 5, noise_stddev=0.01)
    py = walkopt.minimize(noisy_sphere, optimizer="ga", seed=7, max_generations=15,
                          population=20, replacement=0.8, evaluate_copies=True)
    assert py.fbest == summary["best"]["fitness"]
    # A folder that holds results is refused (the CLI's exit 2): ValueError with its message.
    with pytest.raises(ValueError, match="sphere"):
        walkopt.run_study(source_path("configs", "test_sphere.yaml"), out=out)


def test_paper_ga_from_python_matches_the_study(tmp_path):
    """The paper's GA on the walking problem (short episodes, small budget): minimize() over
    the problem finds the best `study run` finds for the same config and seed."""
    paper = walkopt.load_yaml(source_path("configs", "paper_flat.yaml"))
    problem_settings = dict(paper["problem"], runs=1, episode={"time_limit": 1.5})
    params = dict(paper["optimizer"]["params"], population=12)
    study = {"study": "paper_ga_small", "seed": 3, "threads": 2, "problem": problem_settings,
             "optimizer": {"name": "ga", "params": params}, "budget": {"max_evaluations": 40}}
    config = tmp_path / "paper_ga_small.yaml"
    config.write_text(json.dumps(study))  # JSON is YAML
    cli = walkopt.run_study(config, out=tmp_path / "out")
    problem = walkopt.WalkingProblem(problem_settings)
    py = walkopt.minimize(problem, optimizer="ga", seed=3, max_evaluations=40, threads=2,
                          **params)
    assert -py.fbest == cli["summary"]["best"]["fitness"]
    assert py.evaluations == 40


def test_read_reference_results():
    folder = source_path("results", "reference", "paper", "paper_flat_simbody")
    results = walkopt.read_results(folder, use_pandas=False)
    assert results["summary"]["best"]["fitness"] == pytest.approx(133.65154715123768)
    assert results["best"]["genes"]["T"] == pytest.approx(284.9457113111403)
    assert results["generations"][0]["evaluations"] == 150
    with pytest.raises(ValueError, match="folder"):
        walkopt.read_results(source_path("no_such_folder"))

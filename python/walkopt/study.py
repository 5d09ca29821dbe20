"""Studies from Python: run_study() runs `study run`, read_results() reads a results folder."""

import csv
import json
import os
import subprocess

from . import _build_info, _walkopt


def load_yaml(path):
    """A YAML file as plain Python objects (read by yaml-cpp, as the C++ side reads it)."""
    return _walkopt.load_yaml(os.fspath(path))


def _study_command():
    # WALKOPT_STUDY names another `study` executable; the default is this checkout's
    # bin/study, which rebuilds the CLI if needed.
    return os.environ.get("WALKOPT_STUDY") or os.path.join(_build_info.SOURCE_DIR, "bin", "study")


def _number(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def _read_csv(path, pandas):
    if pandas is not None:
        return pandas.read_csv(path)
    with open(path, newline="", encoding="utf-8") as f:
        return [{k: _number(v) for k, v in row.items()} for row in csv.DictReader(f)]


def read_results(folder, use_pandas=None):
    """A results folder as a dict keyed by file name without extension: JSON and YAML files
    as dicts, CSV tables as lists of row dicts (pandas DataFrames when pandas is importable,
    or use_pandas=True; use_pandas=False never). Sub-folders (plots) are skipped."""
    folder = os.fspath(folder)
    if not os.path.isdir(folder):
        raise ValueError(f"folder: not a results folder: {folder}")
    pandas = None
    if use_pandas is not False:
        try:
            import pandas
        except ImportError:
            if use_pandas:
                raise
    out = {}
    for name in sorted(os.listdir(folder)):
        path = os.path.join(folder, name)
        stem, ext = os.path.splitext(name)
        if not os.path.isfile(path) or name.startswith("."):
            continue
        if ext == ".json":
            with open(path, encoding="utf-8") as f:
                out[stem] = json.load(f)
        elif ext in (".yaml", ".yml"):
            out[stem] = load_yaml(path)
        elif ext == ".csv":
            out[stem] = _read_csv(path, pandas)
    return out


def run_study(config, *, out=None, threads=None, seed=None, resume=False):
    """Runs `study run CONFIG` (a study YAML file) and returns read_results() of its folder.
    Raises ValueError with the CLI's one-line message for a bad config (exit 2) and
    RuntimeError if the run fails."""
    config = os.path.abspath(os.fspath(config))
    args = [_study_command(), "run", config]
    if out is None:
        study = load_yaml(config)
        if not isinstance(study, dict) or "study" not in study:
            raise ValueError(f"config: {config}: no `study` name")
        # The CLI resolves `output` against the repository root (bin/study runs there).
        out = os.path.join(_build_info.SOURCE_DIR, study.get("output") or
                           os.path.join("results", str(study["study"])))
    out = os.path.abspath(os.fspath(out))
    args += ["--out", out]
    if threads is not None:
        args += ["--threads", str(int(threads))]
    if seed is not None:
        args += ["--seed", str(int(seed))]
    if resume:
        args.append("--resume")
    proc = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if proc.returncode == 2:
        raise ValueError(proc.stderr.strip().splitlines()[-1])
    if proc.returncode != 0:
        raise RuntimeError(f"study run failed (exit {proc.returncode}): {proc.stderr.strip()}")
    return read_results(out)

#!/usr/bin/python3
"""Kills `study run` with SIGKILL at seeded random moments, resumes it, and checks that the
results equal an uninterrupted run byte for byte; then fills a small "disk" (RLIMIT_FSIZE)
and checks for a clear error and a state that resumes to the same results.

Usage: fault_harness.py STUDY_BIN [--trials N] [--seed S] [--config FILE]
Exit 0 when every comparison holds.
"""
import argparse
import filecmp
import json
import os
import pathlib
import random
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

SOURCE = pathlib.Path(__file__).resolve().parent.parent.parent
# Files whose bytes must match, and what must match of the ones holding wall times or the
# folder's own name (config.yaml's `output:`).
COMPARED = ("evaluations.csv", "best.yaml")


def without_elapsed(path):
    """generations.csv without its last column (elapsed_s, wall time)."""
    return [line.rsplit(",", 1)[0] for line in path.read_text().splitlines()]


def without_output(path):
    return [line for line in path.read_text().splitlines() if not line.startswith("output:")]


def summary_facts(path):
    summary = json.loads(path.read_text())
    return {k: summary.get(k) for k in ("best", "evaluations", "generations", "stop_reason")}


# Evaluations sleep this long (study run's hidden test flag), so a run lasts seconds and the
# kills land inside it rather than in process start-up.
DELAY = ("--debug-eval-delay-ms", "4")


def run(study, config, out, extra=(), preexec=None):
    return subprocess.run([study, "run", config, "--out", out, *DELAY, *extra], capture_output=True,
                          preexec_fn=preexec)


def compare(reference, candidate):
    problems = []
    for name in ("generations.csv", "summary.json", "config.yaml"):
        a, b = pathlib.Path(reference, name), pathlib.Path(candidate, name)
        if not b.exists():
            problems.append("%s missing" % name)
        elif name == "generations.csv" and without_elapsed(a) != without_elapsed(b):
            problems.append("generations.csv differs")
        elif name == "summary.json" and summary_facts(a) != summary_facts(b):
            problems.append("summary.json's best, counts or stop reason differ")
        elif name == "config.yaml" and without_output(a) != without_output(b):
            problems.append("config.yaml differs")
    for name in COMPARED:
        a, b = pathlib.Path(reference, name), pathlib.Path(candidate, name)
        if a.exists() != b.exists():
            problems.append("%s exists in only one folder" % name)
        elif a.exists() and not filecmp.cmp(a, b, shallow=False):
            problems.append("%s differs" % name)
    leftovers = [p.name for p in pathlib.Path(candidate).iterdir() if ".tmp" in p.name]
    if leftovers:
        problems.append("temporary files left: %s" % ", ".join(leftovers))
    return problems


def killed_run(study, config, out, rng, max_delay, log):
    """Starts (or resumes) the study and kills it after a random delay; returns True if it
    finished before the kill."""
    args = [study, "run", config, "--out", out, *DELAY]
    if pathlib.Path(out, "checkpoint.json").exists() or pathlib.Path(out).exists():
        args.append("--resume")
    proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    delay = rng.uniform(0.02, max_delay)
    try:
        proc.wait(timeout=delay)
    except subprocess.TimeoutExpired:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        if proc.returncode != -signal.SIGKILL and proc.returncode != 0:
            raise RuntimeError("run ended with %d, not by the SIGKILL" % proc.returncode)
        if proc.returncode == -signal.SIGKILL:  # else it finished just before the kill
            log.append("killed after %.3f s" % delay)
            return False
    err = proc.stderr.read().decode()
    if proc.returncode != 0:
        raise RuntimeError("run exited %d: %s" % (proc.returncode, err.strip()))
    return True


def kill_trials(study, config, reference, scratch, rng, trials, max_delay):
    failures, kills = 0, 0
    for trial in range(trials):
        out = str(pathlib.Path(scratch, "trial%d" % trial))
        log = []
        try:
            while not killed_run(study, config, out, rng, max_delay, log):
                pass
        except RuntimeError as e:
            print("FAIL trial %d: %s (%s)" % (trial, e, "; ".join(log)))
            failures += 1
            continue
        kills += len(log)
        problems = compare(reference, out)
        print("%s trial %d: %d kills%s" % ("FAIL" if problems else "ok  ", trial, len(log),
                                          (": " + "; ".join(problems)) if problems else ""))
        failures += bool(problems)
        shutil.rmtree(out, ignore_errors=True)
    return failures, kills


def disk_full_trial(study, config, reference, scratch, limit_bytes):
    out = str(pathlib.Path(scratch, "disk_full_%d" % limit_bytes))

    def small_disk():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails (EFBIG)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))

    done = run(study, config, out, preexec=small_disk)
    err = done.stderr.decode()
    problems = []
    if done.returncode == 0:
        problems.append("the run succeeded under a %d-byte file limit" % limit_bytes)
    else:
        last = err.strip().splitlines()[-1] if err.strip() else ""
        if not last.startswith("study: ") or ".csv" not in last and ".json" not in last:
            problems.append("unclear error (no file named): %r" % last)
        err = last
    if pathlib.Path(out).exists():
        resumed = run(study, config, out, extra=("--resume",))
        if resumed.returncode != 0:
            problems.append("resume failed: %s" % resumed.stderr.decode().strip())
        else:
            problems += compare(reference, out)
    print("%s disk full at %d bytes: %s" % ("FAIL" if problems else "ok  ", limit_bytes,
                                           "; ".join(problems) or err.strip()))
    return bool(problems)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("study")
    parser.add_argument("--trials", type=int, default=10)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--config", default=str(SOURCE / "tests/reliability/fault_study.yaml"))
    args = parser.parse_args()
    study = os.path.abspath(args.study)
    rng = random.Random(args.seed)
    with tempfile.TemporaryDirectory(prefix="walkopt_fault_") as scratch:
        reference = str(pathlib.Path(scratch, "reference"))
        start = time.monotonic()
        done = run(study, args.config, reference)
        if done.returncode != 0:
            print("reference run failed: %s" % done.stderr.decode())
            return 1
        seconds = time.monotonic() - start
        print("reference run: %.2f s" % seconds)
        failures, kills = kill_trials(study, args.config, reference, scratch, rng, args.trials,
                                      max_delay=seconds / 4)
        size = pathlib.Path(reference, "evaluations.csv").stat().st_size
        for limit in (size // 3, size // 3 * 2):
            failures += disk_full_trial(study, args.config, reference, scratch, limit)
        print("%d trials, %d kills, %d failures" % (args.trials, kills, failures))
        return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

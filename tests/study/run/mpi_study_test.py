#!/usr/bin/python3
"""Distributed evaluation under a real mpirun (docs/cluster.md): the same study on threads, on
ranks and on ranks x threads gives the same files byte for byte (a cross-engine one too); a
rank killed mid-run ends the launch with the last checkpoint intact, and resuming it on
threads (or the reverse) gives the uninterrupted result; a rank that hangs ends the run with
a one-line error.

Usage: mpi_study_test.py STUDY_BIN MPIRUN
"""
import json
import os
import pathlib
import re
import signal
import subprocess
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent
WALKING = HERE / "data" / "mpi_walking.yaml"
SPHERE = HERE.parent.parent / "reliability" / "fault_study.yaml"
INDIVIDUAL = HERE.parent.parent.parent / "configs" / "gaits" / "paper_table4_flat.yaml"
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def launch(study, mpirun, ranks, args, **kw):
    cmd = ([mpirun, "-n", str(ranks), "--oversubscribe", study] if ranks else [study]) + args
    return subprocess.run(cmd, capture_output=True, text=True, env=kw.pop("env", ENV), **kw)


def facts(folder):
    """What must be identical across layouts: every results file but wall times and names."""
    d = pathlib.Path(folder)
    out = {name: (d / name).read_text() for name in ("evaluations.csv", "best.yaml")}
    out["generations"] = [l.rsplit(",", 1)[0] for l in (d / "generations.csv").read_text().splitlines()]
    summary = json.loads((d / "summary.json").read_text())
    out["summary"] = {k: summary.get(k) for k in ("best", "evaluations", "generations", "stop_reason")}
    if (d / "rescore.json").exists():
        rescore = json.loads((d / "rescore.json").read_text())
        rescore.pop("results_dir", None)
        out["rescore"] = rescore
    return out


def layouts(study, mpirun, tmp):
    reference = None
    for name, ranks, threads in (("1 thread", 0, 1), ("2 threads", 0, 2), ("2 ranks", 2, 1),
                                 ("2 ranks x 2 threads", 2, 2)):
        out = tmp / ("walk_%d_%d" % (ranks, threads))
        r = launch(study, mpirun, ranks, ["run", str(WALKING), "--out", str(out), "--threads", str(threads)])
        check(r.returncode == 0, "walking study on %s runs (%s)" % (name, r.stderr.strip()[-300:]))
        if r.returncode != 0:
            continue
        if ranks:
            check(" on %d ranks" % ranks in r.stderr, "%s: the start line names the ranks" % name)
        got = facts(out)
        if reference is None:
            reference = got
        else:
            for key in reference:
                check(got.get(key) == reference[key], "%s: %s identical to 1 thread" % (name, key))


def engines(study, mpirun, tmp):
    """A cross-engine study (problem.engines) on 2 ranks writes what it writes on 1 thread."""
    config = str(HERE / "data" / "mpi_engines.yaml")
    threaded = launch(study, mpirun, 0, ["run", config, "--out", str(tmp / "eng_t"), "--threads", "1"])
    ranked = launch(study, mpirun, 2, ["run", config, "--out", str(tmp / "eng_r"), "--threads", "1"])
    check(threaded.returncode == 0 and ranked.returncode == 0, "cross-engine study runs on threads and ranks")
    if threaded.returncode == 0 and ranked.returncode == 0:
        check(facts(tmp / "eng_t") == facts(tmp / "eng_r"), "cross-engine study on 2 ranks = 1 thread")


def replay(study, mpirun):
    args = ["replay", str(INDIVIDUAL), "--runs", "3", "--seed", "9", "--json", "--set",
            "episode.time_limit=2"]
    threaded = launch(study, mpirun, 0, args + ["--threads", "2"])
    ranked = launch(study, mpirun, 2, args + ["--threads", "1"])
    check(threaded.returncode == 0 and ranked.returncode == 0, "replay runs on threads and ranks")
    check(threaded.stdout == ranked.stdout and threaded.stdout, "replay on 2 ranks prints what 2 threads print")


def bench(study, mpirun, tmp):
    args = ["bench", str(HERE / "data" / "mpi_bench.yaml"), "--no-plot", "--quiet"]
    threaded = launch(study, mpirun, 0, args + ["--out", str(tmp / "bench_t"), "--threads", "2"])
    ranked = launch(study, mpirun, 2, args + ["--out", str(tmp / "bench_r"), "--threads", "1"])
    check(threaded.returncode == 0 and ranked.returncode == 0, "bench runs on threads and ranks")
    if threaded.returncode or ranked.returncode:
        return
    def runs(d):  # every column but wall_s
        return [l.split(",")[:8] + l.split(",")[9:] for l in (d / "runs.csv").read_text().splitlines()]
    check(runs(tmp / "bench_t") == runs(tmp / "bench_r"), "bench runs.csv on 2 ranks = 2 threads (but wall times)")
    check((tmp / "bench_t" / "traces.csv").read_text() == (tmp / "bench_r" / "traces.csv").read_text(),
          "bench traces.csv on 2 ranks = 2 threads")


def rank_one_pid(root_pid):
    """The process of rank 1 under the mpirun `root_pid`."""
    for proc in pathlib.Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            environ = (proc / "environ").read_bytes().split(b"\0")
        except OSError:
            continue
        if b"OMPI_COMM_WORLD_RANK=1" in environ and (proc / "cmdline").read_bytes().find(b"fault_study") >= 0:
            return int(proc.name)
    return None


def expect_partial(out, reference, what):
    """A killed run's folder: an intact checkpoint of some but not all generations, no summary."""
    done = json.loads((reference / "summary.json").read_text())["generations"]
    got = json.loads((out / "checkpoint.json").read_text())["generations"]
    check(0 < got < done, "%s left a partial checkpoint: %d of %d generations" % (what, got, done))
    check(not (out / "summary.json").exists(), "%s wrote no summary" % what)


def killed_rank(study, mpirun, tmp):
    reference = tmp / "sphere_ref"
    r = launch(study, mpirun, 0, ["run", str(SPHERE), "--out", str(reference), "--threads", "2"])
    check(r.returncode == 0, "reference test-function study runs")
    out = tmp / "sphere_killed"
    cmd = [mpirun, "-n", "2", "--oversubscribe", study, "run", str(SPHERE), "--out", str(out),
           "--threads", "1", "--debug-eval-delay-ms", "20"]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
    victim = None
    deadline = time.time() + 30
    while time.time() < deadline and not (out / "checkpoint.json").exists():
        time.sleep(0.1)
    time.sleep(1.0)
    victim = rank_one_pid(p.pid)
    check(victim is not None, "rank 1 found while the study runs")
    if victim:
        os.kill(victim, signal.SIGKILL)
    _, err = p.communicate(timeout=60)
    check(p.returncode != 0, "the launch ends when a rank dies (exit %s)" % p.returncode)
    # The victim is mpirun's grandchild, not ours to wait for: mpirun reports how it ended.
    # (OpenMPI names the pid, or 0 when it no longer knows it.)
    noticed = re.search(r"rank 1 with PID (\d+) on node \S+ exited on signal 9", " ".join(err.split()))
    check(noticed is not None and int(noticed.group(1)) in (0, victim),
          "mpirun saw rank 1 (pid %s) end on SIGKILL: %s" % (victim, noticed and noticed.group(0)))
    ours = [l for l in err.splitlines() if l.startswith("study: this launch was ended")]
    check(len(ours) == 1 and "--resume" in ours[0], "rank 0 says in one line how to go on: %s" % ours)
    expect_partial(out, reference, "the killed MPI run")
    resumed = launch(study, mpirun, 0, ["run", str(SPHERE), "--out", str(out), "--threads", "2", "--resume"])
    check(resumed.returncode == 0, "the killed MPI run resumes on threads")
    check(facts(out) == facts(reference), "resumed on threads: identical to the uninterrupted run")

    # The reverse: a threaded run killed, resumed under mpirun.
    out2 = tmp / "sphere_threads_killed"
    p = subprocess.Popen([study, "run", str(SPHERE), "--out", str(out2), "--threads", "2",
                          "--debug-eval-delay-ms", "20"], stderr=subprocess.DEVNULL, env=ENV)
    while time.time() < deadline + 30 and not (out2 / "checkpoint.json").exists():
        time.sleep(0.1)
    time.sleep(0.5)
    p.kill()
    p.wait()
    check(p.returncode == -signal.SIGKILL, "the threaded run died by SIGKILL (%s)" % p.returncode)
    expect_partial(out2, reference, "the killed threaded run")
    resumed = launch(study, mpirun, 2, ["run", str(SPHERE), "--out", str(out2), "--threads", "1", "--resume"])
    check(resumed.returncode == 0, "the killed threaded run resumes on 2 ranks")
    check(facts(out2) == facts(reference), "resumed on ranks: identical to the uninterrupted run")


def bad_timeout(study, mpirun, tmp):
    env = dict(ENV, WALKOPT_RANK_TIMEOUT_S="soon")
    out = tmp / "bad_timeout"
    r = launch(study, mpirun, 2, ["run", str(SPHERE), "--out", str(out)], env=env, timeout=60)
    # Each rank may say it, and mpirun's own banner can cut into a rank's line: look for the
    # message itself, whole on one line.
    ours = [l for l in r.stderr.splitlines() if "WALKOPT_RANK_TIMEOUT_S" in l]
    check(r.returncode == 2, "a bad WALKOPT_RANK_TIMEOUT_S exits 2 (exit %s)" % r.returncode)
    check(any(l.startswith("study: WALKOPT_RANK_TIMEOUT_S: expected a positive number") for l in ours),
          "one line names it: %s" % ours)
    check(not out.exists(), "nothing is written")


def hung_rank(study, mpirun, tmp):
    env = dict(ENV, WALKOPT_RANK_TIMEOUT_S="1")
    r = launch(study, mpirun, 2, ["run", str(SPHERE), "--out", str(tmp / "hang"), "--threads", "1",
                                  "--debug-eval-delay-ms", "3000"], env=env, timeout=120)
    ours = [l for l in r.stderr.splitlines() if "has not answered" in l]
    check(r.returncode != 0, "a rank that does not answer ends the run (exit %s)" % r.returncode)
    check(len(ours) == 1 and "rank 1" in ours[0] and "--resume" in ours[0],
          "one line says which rank and how to go on: %s" % ours)


def main():
    study, mpirun = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as d:
        tmp = pathlib.Path(d)
        layouts(study, mpirun, tmp)
        engines(study, mpirun, tmp)
        replay(study, mpirun)
        bench(study, mpirun, tmp)
        killed_rank(study, mpirun, tmp)
        bad_timeout(study, mpirun, tmp)
        hung_rank(study, mpirun, tmp)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

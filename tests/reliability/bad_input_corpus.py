#!/usr/bin/python3
"""Runs the bad-input corpus (bad_input_cases.txt) against the real `study` binary.

Each case runs in a fresh folder that holds only its input files. It passes when the exit code
is the one stated, stderr is exactly one line naming every stated key path (and the input file,
where there is one), and no file in the folder was created, changed or removed.

Usage: bad_input_corpus.py STUDY_BIN [CASES_FILE] [-k NAME_SUBSTRING]
"""
import hashlib
import os
import pathlib
import shlex
import shutil
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = HERE.parent.parent


def parse_cases(text):
    """Blocks: '=== name', 'key: value' lines, then '--- FILE' sections with the file's text."""
    cases, case, current_file = [], None, None
    for line in text.splitlines(keepends=True):
        if line.startswith("=== "):
            case = {"name": line[4:].strip(), "files": {}, "setup": [], "names": []}
            cases.append(case)
            current_file = None
        elif case is None or (current_file is None and line.lstrip().startswith("#")):
            continue
        elif line.startswith("--- "):
            current_file = line[4:].strip()
            case["files"][current_file] = ""
        elif current_file is not None:
            case["files"][current_file] += line
        elif line.strip():
            key, _, value = line.partition(":")
            key, value = key.strip(), value.strip()
            if key == "setup":
                case["setup"].append(value)
            elif key == "names":
                case["names"].append(value)
            else:
                case[key] = value
    return cases


def snapshot(folder):
    state = {}
    for path in sorted(pathlib.Path(folder).rglob("*")):
        rel = str(path.relative_to(folder))
        if path.is_symlink() or not path.is_file():
            state[rel] = "dir" if path.is_dir() else "other"
            continue
        try:
            state[rel] = hashlib.sha256(path.read_bytes()).hexdigest()
        except OSError:
            state[rel] = "unreadable:%o" % path.stat().st_mode
    return state


def drop_to_nobody():
    if os.geteuid() == 0:  # root reads any file: the unreadable cases run as nobody
        os.setgroups([])
        os.setgid(65534)
        os.setuid(65534)


def run_case(case, study, scratch):
    folder = pathlib.Path(tempfile.mkdtemp(prefix="case_", dir=scratch))
    env = dict(os.environ, STUDY=study, SOURCE=str(SOURCE), LC_ALL="C")
    for name, text in case["files"].items():
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).write_text(text)
    for command in case["setup"]:
        done = subprocess.run(command, shell=True, cwd=folder, env=env, capture_output=True)
        if done.returncode != 0:
            return "setup failed: %s: %s" % (command, done.stderr.decode(errors="replace"))
    before = snapshot(folder)
    as_nobody = case.get("user") == "nobody"
    if as_nobody:
        os.chmod(folder, 0o777)
    args = [a.replace("{SOURCE}", str(SOURCE)) for a in shlex.split(case["args"])]
    try:
        done = subprocess.run([study] + args, cwd=folder, env=env, capture_output=True,
                              timeout=float(case.get("timeout", 120)),
                              preexec_fn=drop_to_nobody if as_nobody else None)
    except subprocess.TimeoutExpired:
        return "timed out"
    err = done.stderr.decode(errors="replace")
    problems = []
    if done.returncode != int(case["exit"]):
        problems.append("exit %d, expected %s" % (done.returncode, case["exit"]))
    if err.count("\n") != 1 or not err.endswith("\n"):
        problems.append("stderr is not one line")
    for name in case["names"] + ([case["file"]] if "file" in case else []):
        if name not in err:
            problems.append("message does not name %r" % name)
    after = snapshot(folder)
    if after != before:
        changed = sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))
        problems.append("files written or changed: %s" % ", ".join(changed))
    shutil.rmtree(folder, ignore_errors=True)
    if problems:
        return "; ".join(problems) + "\n    stderr: " + err.strip()[:400]
    return None


def main():
    argv = sys.argv[1:]
    pattern = ""
    if "-k" in argv:
        i = argv.index("-k")
        pattern = argv[i + 1]
        del argv[i:i + 2]
    study = os.path.abspath(argv[0])
    cases_file = pathlib.Path(argv[1]) if len(argv) > 1 else HERE / "bad_input_cases.txt"
    cases = [c for c in parse_cases(cases_file.read_text()) if pattern in c["name"]]
    failed = 0
    with tempfile.TemporaryDirectory(prefix="walkopt_bad_input_") as scratch:
        os.chmod(scratch, 0o755)
        for case in cases:
            problem = run_case(case, study, scratch)
            print("%-4s %s" % ("FAIL" if problem else "ok", case["name"]))
            if problem:
                failed += 1
                print("    " + problem)
    print("%d cases, %d failed" % (len(cases), failed))
    return 1 if failed or not cases else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""The installed CMake package, end to end (docs/cmake-package.md).

Installs the build tree into a temporary prefix (`cmake --install`), moves the prefix (the
package is relocatable), then from outside the tree: compiles every installed header in one
C++20 translation unit with NDEBUG and without Simbody's include path, configures and builds
examples/consumer against the prefix, and checks that
  * walk_individual walks the paper's Table 4 individual (datasheet robot, and the authors'
    V-REP robot with its noise) with the URDF and individual file of the prefix, and prints
    the same score as the installed `study replay --json` of the same individual and seed;
  * the installed `study` reads its URDF from the prefix (`study env info`);
  * minimize (CMA-ES through the Optimizer interface) finds the Rosenbrock minimum.
Prints the install tree's size and the time of each step.

Usage: package_test.py --build BUILD_DIR --source SOURCE_DIR --cmake CMAKE --cxx CXX [--jobs N]
"""
import argparse
import json
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import time

SEED = 7  # any seed: both sides get the same one
SIMBODY_INCLUDE = re.compile(r'#\s*include\s*[<"](SimTK|simbody|Simbody|mujoco)', re.I)
HEADER_PROJECT = """cmake_minimum_required(VERSION 3.22)
project(walkopt_headers LANGUAGES CXX)
find_package(walkopt REQUIRED)
add_library(all_headers OBJECT all_headers.cc)
target_link_libraries(all_headers PRIVATE walkopt::study)
"""
timings = {}


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(1)


def run(name, command, cwd=None):
    """Runs a command, timing it under `name`; its output on failure."""
    start = time.perf_counter()
    proc = subprocess.run([str(c) for c in command], cwd=cwd, capture_output=True, text=True)
    timings[name] = timings.get(name, 0) + time.perf_counter() - start
    if proc.returncode != 0:
        fail(f"{name}: exit {proc.returncode}: {' '.join(map(str, command))}\n"
             f"{proc.stdout[-4000:]}\n{proc.stderr[-4000:]}")
    return proc.stdout


def tree_size(root):
    return sum(f.stat().st_size for f in root.rglob("*") if f.is_file())


def install(args, tmp):
    """Installs into tmp/stage, then moves it to tmp/prefix: nothing may name the old path."""
    stage, prefix = tmp / "stage", tmp / "prefix"
    run("install", [args.cmake, "--install", args.build, "--prefix", stage])
    stage.rename(prefix)
    for required in ["bin/study", "lib/cmake/walkopt/walkopt-config.cmake",
                     "lib/cmake/walkopt/walkopt-config-version.cmake",
                     "include/walkopt/env/walking_env.h", "share/walkopt/env/models/nao_h25.urdf",
                     "share/walkopt/configs/gaits/paper_table4_flat.yaml"]:
        if not (prefix / required).is_file():
            fail(f"the install tree has no {required}")
    for config in (prefix / "lib/cmake/walkopt").glob("*.cmake"):
        if str(stage) in config.read_text():
            fail(f"{config} names the prefix it was installed to")
    return prefix


def check_headers(args, prefix, tmp):
    """No installed header includes Simbody or MuJoCo; all of them compile as C++20 with
    NDEBUG in a project that only has the package (Simbody's include path is not exported)."""
    headers = sorted((prefix / "include").rglob("*.h"))
    for header in headers:
        if SIMBODY_INCLUDE.search(header.read_text()):
            fail(f"{header} includes a Simbody or MuJoCo header")
    project = tmp / "headers"
    project.mkdir()
    (project / "CMakeLists.txt").write_text(HEADER_PROJECT)
    (project / "all_headers.cc").write_text(
        "".join(f'#include "{h.relative_to(prefix / "include" / "walkopt")}"\n' for h in headers))
    configure(args, project, tmp / "headers-build", prefix, "headers")
    run("headers", [args.cmake, "--build", tmp / "headers-build"])
    return len(headers)


def configure(args, source, build, prefix, name):
    run(name, [args.cmake, "-S", source, "-B", build, f"-DCMAKE_PREFIX_PATH={prefix}",
               f"-DCMAKE_CXX_COMPILER={args.cxx}", "-DCMAKE_BUILD_TYPE=Release"])


def parse_score(output):
    match = re.search(r"^score: (\S+)$", output, re.M)
    if not match:
        fail(f"walk_individual printed no score:\n{output}")
    return float(match.group(1))


def compare_walk(build, prefix, tmp, individual, seed, urdf):
    """walk_individual's score against the installed study replay's fitness, exactly; with no
    individual and seed, walk_individual's defaults (Table 4 from the prefix, seed 0)."""
    command = [build / "walk_individual"] + ([individual, seed] if seed is not None else [])
    output = run("walk_individual", command, cwd=tmp)
    print(output, end="")
    robot = re.search(r"^robot: (\S+)", output, re.M)
    if not robot or robot.group(1) != str(prefix / "share/walkopt/env/models" / urdf):
        fail(f"walk_individual's robot is not the prefix's {urdf}:\n{output}")
    replay = json.loads(run("study replay", [prefix / "bin/study", "replay", individual,
                                             "--seed", seed or 0, "--json"], cwd=tmp))
    consumer = parse_score(output)
    print(f"  = study replay --seed {seed or 0}: {replay['fitness']!r}")
    if consumer != replay["fitness"]:
        fail(f"walk_individual ({consumer!r}) and study replay ({replay['fitness']!r}) disagree")


def check_walks(build, prefix, tmp):
    individuals = prefix / "share/walkopt/configs/gaits"
    compare_walk(build, prefix, tmp, individuals / "paper_table4_flat.yaml", None, "nao_h25.urdf")
    compare_walk(build, prefix, tmp, individuals / "paper_table4_flat.yaml", SEED, "nao_h25.urdf")
    # The authors' V-REP robot: its own URDF, and noise, so the seed matters.
    compare_walk(build, prefix, tmp, individuals / "paper_table4_flat_vrep.yaml", SEED,
                 "nao_h25_vrep.urdf")


def check_study(prefix, tmp):
    info = json.loads(run("study env info", [prefix / "bin/study", "env", "info"], cwd=tmp))
    if not str(info.get("urdf", "")).startswith(str(prefix)):
        fail(f"the installed study does not read the prefix's URDF: {info.get('urdf')}")


def check_minimize(build, tmp):
    output = run("minimize", [build / "minimize"], cwd=tmp)
    print(output, end="")
    best = re.search(r"^best objective: (\S+)$", output, re.M)
    x = re.search(r"^best x:(.*)$", output, re.M)
    if not best or float(best.group(1)) > 1e-8:
        fail("minimize did not reach the Rosenbrock minimum")
    values = [float(v) for v in x.group(1).split()]
    if len(values) != 4 or any(abs(v - 1) > 1e-3 for v in values):
        fail(f"minimize's best x is not (1, 1, 1, 1): {values}")


def main():
    parser = argparse.ArgumentParser()
    for flag in ["--build", "--source", "--cmake", "--cxx"]:
        parser.add_argument(flag, required=True)
    parser.add_argument("--jobs", default=os.environ.get("WALKOPT_JOBS", "1"))
    args = parser.parse_args()
    start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="walkopt-package-") as tmp_name:
        tmp = pathlib.Path(tmp_name)
        prefix = install(args, tmp)
        size = tree_size(prefix)
        headers = check_headers(args, prefix, tmp)
        build = tmp / "consumer-build"
        configure(args, pathlib.Path(args.source) / "examples/consumer", build, prefix,
                  "consumer configure")
        run("consumer build", [args.cmake, "--build", build, "-j", args.jobs])
        check_walks(build, prefix, tmp)
        check_study(prefix, tmp)
        check_minimize(build, tmp)
    print(f"install tree {size / 1e6:.1f} MB; {headers} headers compiled without Simbody")
    for name, seconds in timings.items():
        print(f"  {name}: {seconds:.1f} s")
    print(f"total {time.perf_counter() - start:.1f} s")


if __name__ == "__main__":
    main()

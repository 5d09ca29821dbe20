"""Every ctest entry of a build folder has a timeout and the label `fast` or `slow`, and every
gtest entry also the label of its source folder (ctest -L env), as tests/CMakeLists.txt means
them to: checked on what ctest itself reads (--show-only=json-v1), not on the CMake code.

usage: ctest_properties.py BUILD_DIR"""

import json
import os
import re
import subprocess
import sys

BINARY = re.compile(r"^(\w+?)(_slow)?_tests$")


def main(build):
    shown = subprocess.run(["ctest", "--show-only=json-v1"], cwd=build, check=True,
                           capture_output=True, text=True).stdout
    tests = json.loads(shown)["tests"]
    problems, folders = [], {}
    for test in tests:
        props = {p["name"]: p["value"] for p in test.get("properties", [])}
        labels = set(props.get("LABELS", []))
        name = test["name"]
        if not props.get("TIMEOUT", 0) > 0:
            problems.append(f"{name}: no TIMEOUT")
        if len(labels & {"fast", "slow"}) != 1:
            problems.append(f"{name}: labels {sorted(labels)}: expected one of fast, slow")
        command = test.get("command") or [""]
        binary = BINARY.match(os.path.basename(command[0]))
        if binary:
            folder, slow = binary.group(1), bool(binary.group(2))
            folders[folder] = folders.get(folder, 0) + 1
            if folder not in labels:
                problems.append(f"{name}: labels {sorted(labels)}: no folder label {folder}")
            if ("slow" in labels) != slow:
                problems.append(f"{name}: labels {sorted(labels)} in {binary.group(0)}")
    for problem in problems[:20]:
        print(problem)
    if problems:
        print(f"ctest_properties: {len(problems)} problem(s) in {len(tests)} tests")
        return 1
    print(f"ctest_properties: {len(tests)} tests, each with a timeout and fast or slow; gtest "
          "entries by folder: " + ", ".join(f"{k} {v}" for k, v in sorted(folders.items())))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))

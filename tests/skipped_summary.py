"""One line naming every test ctest did not run and why, from ctest's JUnit file (bin/test).

The reason is taken from the test's output: a line `skipped: REASON` (the project's own skip
entries; the browser test prints `SKIP: REASON`), pytest's `-rs` line `SKIPPED [n] file:line: REASON`, or the message after gtest's
`file:line: Skipped`; else ctest's own (a skip return code, a disabled test)."""

import re
import sys
import xml.etree.ElementTree as ET

PYTEST = re.compile(r"^SKIPPED \[\d+\] [^:]+:\d+: (.+)$", re.M)
OWN = re.compile(r"^(?:skipped|SKIP): (.+)$", re.M)
GTEST = re.compile(r"^\S+:\d+: Skipped\n(.+?)\n\[  SKIPPED \]", re.M | re.S)


def reason(case):
    out = case.findtext("system-out") or ""
    for pattern in (OWN, PYTEST, GTEST):
        found = pattern.search(out)
        if found:
            return " ".join(found.group(1).split())
    skipped = case.find("skipped")
    return skipped.get("message", "not run") if skipped is not None else "not run"


def main(path):
    cases = ET.parse(path).getroot().iter("testcase")
    total, skipped = 0, []
    for case in cases:
        total += 1
        if case.get("status") in ("notrun", "disabled"):
            skipped.append(f"{case.get('name')} ({reason(case)})")
    if skipped:
        print(f"bin/test: skipped {len(skipped)} of {total}: " + "; ".join(skipped))
    else:
        print(f"bin/test: nothing skipped ({total} tests)")


if __name__ == "__main__":
    main(sys.argv[1])

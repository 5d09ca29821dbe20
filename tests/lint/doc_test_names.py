"""Every test the docs name exists: in docs/ and README.md, a name after "test"/"tests"
(test `Name` shows ...), after "ctest"/"CTest" (ctest `Name`), a backticked `SuiteTest`,
`SuiteTest.Name` or `test_name`, and every pattern of a `--gtest_filter=` must name a gtest
test (TEST/TEST_F/TEST_P in tests/), a pytest function (def test_* in tests/python/) or a ctest
entry (add_test in tests/CMakeLists.txt, python.<file>), so a doc cannot credit a test that was
renamed or never written.

usage: doc_test_names.py SOURCE_DIR       exit 0 when every name exists, 1 otherwise
       doc_test_names.py --self-test      a planted missing name must fail, a real one pass"""

import fnmatch
import pathlib
import re
import sys
import tempfile

GTEST = re.compile(r"\bTEST(?:_F|_P)?\(\s*(\w+)\s*,\s*(\w+)\s*\)")
PYTEST = re.compile(r"^\s*def (test_\w+)\(", re.M)
ADD_TEST = re.compile(r"add_test\(\s*NAME\s+([\w.]+)")
# "test `A`", "tests `A`, `B` and `C`", "ctest `A`": the run of backticked names after the word.
AFTER_WORD = re.compile(r"\b([Tt]ests?|ctest|CTest)\s+((?:`[^`\n]+`(?:,\s*|\s+and\s+|\s+or\s+)?)+)")
TICKED = re.compile(r"`([^`\n]+)`")
# A backticked name that is a test's by its form alone.
TEST_LIKE = re.compile(r"^(?:[A-Z]\w*Test(?:\.\w+(?:/\w+)?)?|test_\w+|python\.test_\w+)$")
FILTER = re.compile(r"--gtest_filter=['\"]?([^'\"\s`)]+)")
IDENT = re.compile(r"^[A-Za-z_][\w.*/]*$")


def known_names(root):
    """Glob candidates for gtest (Suite.Name, and a parameterised form), pytest and ctest."""
    gtest, names = set(), set()
    for path in (root / "tests").rglob("*.cc"):
        for suite, name in GTEST.findall(path.read_text(errors="replace")):
            gtest.update({f"{suite}.{name}", f"P/{suite}.{name}/0"})
            names.update({suite, name, f"{suite}.{name}"})
    for path in (root / "tests" / "python").glob("test_*.py"):
        names.add(f"python.{path.stem}")
        names.update(PYTEST.findall(path.read_text(errors="replace")))
    cmake = root / "tests" / "CMakeLists.txt"
    if cmake.exists():
        names.update(ADD_TEST.findall(cmake.read_text()))
    return gtest, names


def docs(root):
    files = sorted((root / "docs").rglob("*.md")) if (root / "docs").exists() else []
    return files + ([root / "README.md"] if (root / "README.md").exists() else [])


def check(root):
    gtest, names = known_names(root)
    missing, checked = [], 0
    for path in docs(root):
        text = path.read_text(errors="replace")
        line_of = lambda pos: text.count("\n", 0, pos) + 1  # noqa: E731
        claimed = []  # (position, name, how)
        for m in AFTER_WORD.finditer(text):
            for name in TICKED.findall(m.group(2)):
                if IDENT.match(name) and "/" not in name:
                    claimed.append((m.start(), name, m.group(1)))
        for m in TICKED.finditer(text):
            if TEST_LIKE.match(m.group(1)):
                claimed.append((m.start(), m.group(1), "name"))
        checked += len(claimed)
        for position, name, how in claimed:
            if name not in names and not any(fnmatch.fnmatchcase(g, name) for g in gtest):
                missing.append(f"{path.relative_to(root)}:{line_of(position)}: {how} `{name}`")
        for m in FILTER.finditer(text):
            for pattern in m.group(1).split(":"):
                checked += 1
                if not any(fnmatch.fnmatchcase(g, pattern) for g in gtest):
                    missing.append(f"{path.relative_to(root)}:{line_of(m.start())}: "
                                   f"--gtest_filter pattern {pattern} selects no test")
    for line in sorted(set(missing)):
        print(f"{line}: no such test")
    print(f"doc_test_names: {checked} test names in docs/ and README.md, {len(set(missing))} missing")
    return 1 if missing else 0


def self_test():
    """A tree with one real test of each kind; a planted unknown name must fail the check."""
    with tempfile.TemporaryDirectory() as d:
        root = pathlib.Path(d)
        (root / "tests" / "python").mkdir(parents=True)
        (root / "docs").mkdir()
        (root / "tests" / "a_test.cc").write_text("TEST(WidgetTest, SpinsFreely) {}\n")
        (root / "tests" / "python" / "test_w.py").write_text("def test_widget_spins():\n")
        (root / "tests" / "CMakeLists.txt").write_text("add_test(NAME WidgetCorpus COMMAND x)\n")
        doc = root / "docs" / "w.md"
        good = ("Test `SpinsFreely` shows it; `WidgetTest.SpinsFreely`, tests `test_widget_spins`"
                " and `python.test_w`, ctest `WidgetCorpus`, `--gtest_filter='Widget*'`.\n")
        doc.write_text(good)
        results = [check(root) == 0]
        for planted in ("test `SpinsSlowly` shows it", "Test `Spins` checks it", "`WidgetTest.Wobbles`", "ctest `Gone`",
                        "`--gtest_filter='*Spins*:Gadget*'`", "tests `SpinsFreely` and `Rolls`"):
            doc.write_text(good + planted + "\n")
            print(f"planted: {planted}")
            results.append(check(root) == 1)
    print("self-test: " + ("passed" if all(results) else f"FAILED {results}"))
    return 0 if all(results) else 1


if __name__ == "__main__":
    if sys.argv[1:] == ["--self-test"]:
        sys.exit(self_test())
    sys.exit(check(pathlib.Path(sys.argv[1])))

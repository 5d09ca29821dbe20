#!/usr/bin/python3
"""Every repository path named in the tree's text (docs, comments, configs, scripts) exists.

A path is a word that starts with one of the tree's top-level folders (configs/, docs/, env/,
...); it must name a file or folder of the tree, relative to the root or, failing that, to the
file that names it (there a config may be named without its .yaml, as
configs/experiments/README.md names studies). Globs must match something. A relative Markdown
link must name a file or folder relative to its file, and its #anchor, if any, a heading of the
target (slugged as GitHub does). Exempt by rule, not by name:
  - placeholders: a segment in capitals (configs/NAME.yaml, results/STUDY/) or named x
    (configs/x.yaml), or holding <, {, $;
  - run outputs: results/... other than results/reference/... and results/README.md (a study
    writes its folder there when it runs);
  - paths in another repository: paths after an `owner/name path` citation on the same line,
    e.g. "cyberbotics/webots docs/reference/motor.md" in docs/facts/;
  - in tests/, lines that are code rather than comments (tests build their own trees in
    temporary folders);
  - folders that moved, named where the code refuses or maps their old paths: MOVED below;
  - vendored and binary files: VENDORED below.
Usage: path_lint.py SOURCE_DIR
"""
import fnmatch
import glob
import os
import re
import subprocess
import sys

# Vendored text (not written for this project) and binary files.
VENDORED = [
    "results/reference/views/*.html",  # three.js inlined into each page
    "tests/browser/package-lock.json",  # npm's lock file
    "*.png", "*.jpg", "*.ttt", "*.stl", "*.dae",
]
# Old folders a user may still type; the code names the new one (problems/individual.cc).
MOVED = ["configs/individuals/"]
COMMENT = re.compile(r"^\s*(//|#|/?\*|<!--)")
CITED_REPO = re.compile(r"(?<![\w./-])([\w.-]+)/[\w.-]+(?: @[0-9a-f]{6,40})?:? [\w.-]+/")
LINK = re.compile(r"\]\(([^)#\s]*)(?:#([^)\s]*))?\)")
TRAIL = ".,;:'\")`]"


def tracked_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files"], capture_output=True, text=True,
                             check=True).stdout
        return [f for f in out.split("\n") if f]
    except (subprocess.CalledProcessError, FileNotFoundError):
        files = []
        for d, dirs, names in os.walk(root):
            dirs[:] = [x for x in dirs if x not in (".git", "build") and not x.startswith("build-")]
            files += [os.path.relpath(os.path.join(d, n), root) for n in names]
        return files


def placeholder(path):
    if any(c in path for c in "<>{}$@"):
        return True
    return any(re.fullmatch(r"[A-Z][A-Z_0-9]*(\.\w+)?|x(\.\w+)?", seg)
               for seg in path.split("/"))


def run_output(path):
    return (path.startswith("results/") and not path.startswith("results/reference/")
            and path != "results/README.md")


def exists(root, base, path):
    relative = os.path.normpath(os.path.join(base, path))
    for candidate in (path, relative, relative + ".yaml"):
        full = os.path.join(root, candidate)
        if "*" in candidate or "?" in candidate:
            if glob.glob(full):
                return True
        elif os.path.exists(full):
            return True
    return False


def anchors(full, cache={}):
    """GitHub's heading slugs of a Markdown file: lower case, punctuation dropped, spaces to -."""
    if full not in cache:
        slugs = set()
        with open(full, encoding="utf-8") as text:
            fenced = False
            for line in text:
                if line.startswith("```"):
                    fenced = not fenced
                heading = re.match(r"#{1,6} +(.*?)\s*$", line)
                if heading and not fenced:
                    slug = re.sub(r"[^\w\- ]", "", heading.group(1).lower()).replace(" ", "-")
                    n, candidate = 0, slug
                    while candidate in slugs:
                        n += 1
                        candidate = f"{slug}-{n}"
                    slugs.add(candidate)
        cache[full] = slugs
    return cache[full]


def bad_anchor(root, f, target, anchor):
    if not anchor:
        return False
    md = f if not target else os.path.normpath(os.path.join(os.path.dirname(f), target))
    full = os.path.join(root, md)
    return md.endswith(".md") and os.path.isfile(full) and anchor not in anchors(full)


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    files = [f for f in tracked_files(root) if os.path.isfile(os.path.join(root, f))]
    tops = sorted({f.split("/")[0] for f in files if "/" in f}, key=len, reverse=True)
    word = re.compile(r"(?<![\w./~$-])((?:%s)/[\w./*?{}<>$@+-]*)" % "|".join(map(re.escape, tops)))
    missing = []
    for f in files:
        if any(fnmatch.fnmatch(f, pattern) for pattern in VENDORED):
            continue
        try:
            with open(os.path.join(root, f), encoding="utf-8") as text:
                lines = text.read().split("\n")
        except UnicodeDecodeError:
            continue
        base = os.path.dirname(f)
        for number, line in enumerate(lines, 1):
            if f.startswith("tests/") and not COMMENT.match(line):
                continue
            found = [(m.start(1), m.group(1)) for m in word.finditer(line)]
            if f.endswith(".md"):
                for m in LINK.finditer(line):
                    if re.match(r"[a-z]+:", m.group(1)):
                        continue
                    target = os.path.normpath(os.path.join(base, m.group(1)))
                    if m.group(1) and not os.path.exists(os.path.join(root, target)):
                        missing.append(f"{f}:{number}: {m.group(1)} (link)")
                    if bad_anchor(root, f, m.group(1), m.group(2)):
                        missing.append(f"{f}:{number}: {m.group(1)}#{m.group(2)} (no such heading)")
            for start, path in found:
                path = path.rstrip(TRAIL)
                if not path or placeholder(path) or run_output(path) or path in MOVED:
                    continue
                cited = CITED_REPO.search(line[:start + 1] + path)
                if cited and cited.group(1) not in tops:
                    continue
                if not exists(root, base, path):
                    missing.append(f"{f}:{number}: {path}")
    for m in sorted(set(missing)):
        print(f"path_lint: no such path: {m}", file=sys.stderr)
    if missing:
        return 1
    print(f"path_lint: {len(files)} files, every named path exists")
    return 0


if __name__ == "__main__":
    sys.exit(main())

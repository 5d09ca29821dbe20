#!/usr/bin/env bash
# path_lint.py passes a tree whose named paths exist or are exempt by its rules, and fails on a
# planted missing path, a broken relative link and a link to a missing heading.
# Usage: tests/lint/path_lint_selftest.sh PATH_LINT
set -uo pipefail
lint="${1:?usage: path_lint_selftest.sh PATH_LINT}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
status=0
tree="$tmp/tree"
run() { err="$(/usr/bin/python3 "$lint" "$tree" 2>&1 >/dev/null)"; code=$?; }
expect() {  # expect CODE PATTERN
  if [ "$code" -ne "$1" ]; then echo "selftest: expected exit $1, got $code: $err" >&2; status=1; fi
  if [ -n "$2" ] && ! grep -qF "$2" <<< "$err"; then
    echo "selftest: expected '$2' in: $err" >&2; status=1
  fi
}
mkdir -p "$tree/configs/experiments/flat" "$tree/docs/results" "$tree/results/reference/views" \
         "$tree/tests"
touch "$tree/configs/experiments/flat/a.yaml"
printf '# Top\n## A heading, with: punctuation\n' > "$tree/docs/guide.md"
cat > "$tree/docs/results/log.md" <<'MD'
Run configs/experiments/flat/a.yaml; see [the guide](../guide.md#a-heading-with-punctuation),
[here](#log) and docs/guide.md. Outputs: results/a/best.yaml, results/STUDY/, configs/NAME.yaml,
configs/x.yaml, configs/experiments/*/a.yaml.
Cited elsewhere: cyberbotics/webots docs/reference/m.md.
# Log
MD
printf 'Studies: `flat/a`.\n' > "$tree/configs/experiments/README.md"
printf '<script>docs/vendored/three.js</script>\n' > "$tree/results/reference/views/v.html"
printf 'write("docs/made_up_by_the_test.md");\n// a comment naming docs/guide.md\n' \
  > "$tree/tests/t.cc"
run; expect 0 ""

printf 'See configs/experiments/flat/b.yaml.\n' > "$tree/docs/bad.md"
run; expect 1 "docs/bad.md:1: configs/experiments/flat/b.yaml"
printf 'See [x](results/log.md) and [y](../docs/guide.md).\n' > "$tree/docs/bad.md"
run; expect 0 ""
printf 'See [x](results/missing.md).\n' > "$tree/docs/bad.md"
run; expect 1 "docs/bad.md:1: results/missing.md (link)"
printf 'See [x](guide.md#no-such-heading).\n' > "$tree/docs/bad.md"
run; expect 1 "guide.md#no-such-heading (no such heading)"
rm "$tree/docs/bad.md"
printf '// names docs/gone.md\n' >> "$tree/tests/t.cc"
run; expect 1 "tests/t.cc:3: docs/gone.md"
exit "$status"

#!/usr/bin/env bash
# The lint fails on each thing it guards: process wording, a long README, an invalid config;
# and passes a clean tree that uses the legitimate words.
# Usage: tests/lint/project_lint_selftest.sh LINT_SCRIPT STUDY_BINARY
set -uo pipefail
lint="${1:?}"
study="${2:?}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
status=0
expect() {  # expect CODE PATTERN: last run's exit code and a line of its stderr
  if [ "$code" -ne "$1" ]; then echo "selftest: expected exit $1, got $code: $err" >&2; status=1; fi
  if [ -n "$2" ] && ! grep -qE "$2" <<< "$err"; then
    echo "selftest: expected '$2' in: $err" >&2; status=1
  fi
}
run() { err="$(cd "$tmp/tree" && "$lint" "$tmp/tree" "$study" 2>&1 >/dev/null)"; code=$?; }

mkdir -p "$tmp/tree/configs/bench" "$tmp/tree/docs"
printf 'study: ok\nproblem: {type: sphere, dimension: 2}\noptimizer: {name: random}\nbudget: {max_evaluations: 4}\n' \
  > "$tmp/tree/configs/ok.yaml"
printf 'bench: not a study\n' > "$tmp/tree/configs/bench/b.yaml"
printf '# walkopt\nA GP ses''sion, the iss''ue of a noisy score, a stage 2 study.\n' > "$tmp/tree/README.md"
run; expect 0 ""

printf 'Under the physics of ses''sions 1-6 (Ses''sion 8, iss''ue 7).\n' > "$tmp/tree/docs/log.md"
run; expect 1 "development-process wording: docs/log.md:1:"
rm "$tmp/tree/docs/log.md"

seq 251 >> "$tmp/tree/README.md"
run; expect 1 "README.md: 253 lines"
printf '# walkopt\n' > "$tmp/tree/README.md"

printf 'study: bad\nbudgte: 3\n' > "$tmp/tree/configs/bad.yaml"
run; expect 1 "configs/bad.yaml does not validate"
exit "$status"

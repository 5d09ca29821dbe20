#!/usr/bin/env bash
# The project's own lint: files speak of the project, not of how it was developed; README.md
# stays short; every study config under configs/ validates.
# Usage: tests/lint/project_lint.sh SOURCE_DIR STUDY_BINARY
set -uo pipefail
src="${1:?usage: project_lint.sh SOURCE_DIR STUDY_BINARY}"
study="${2:?usage: project_lint.sh SOURCE_DIR STUDY_BINARY}"
cd "$src" || exit 2
failed=0
fail() { echo "lint: $*" >&2; failed=1; }

# 1. Words of the development process. Legitimate uses (a GP's working run, a problem "of a
# negative step") do not match: only the numbered ones and the phrases around them. The words are
# split in two quoted halves (bash joins them) so this file does not match itself.
patterns=(
  '\bses''sions?[ -]#?[0-9]'
  '\biss''ues?[ -]#?[0-9]'
  '\biss''ue [0-9]+'"'"'s'
  'physics of ses''sions'
  '\b(this|that|earlier|later|previous|next|last) ses''sion'
  '\b(this|that|the) iss''ue'"'"'s\b'
  '\bthe iss''ue'"'"'s target'
  '\blab notebook'
)
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files)
else
  mapfile -t files < <(find . -path ./build -prune -o -path ./.git -prune -o -type f -print |
                       sed 's|^\./||')
fi
lint_files=()
for f in "${files[@]}"; do
  case "$f" in
    tests/lint/project_lint*.sh) continue ;;        # the patterns and their self-test
    results/reference/views/*.html) continue ;;     # minified three.js inlined
    *.png | *.jpg | *.ttt | *.stl | *.dae) continue ;;
  esac
  [ -f "$f" ] && lint_files+=("$f")
done
regex="$(IFS='|'; echo "${patterns[*]}")"
if hits="$(grep -nIiE "$regex" -- "${lint_files[@]}")"; then
  while IFS= read -r hit; do fail "development-process wording: ${hit:0:160}"; done <<< "$hits"
fi

# 2. README.md is a user's page, not a log.
lines=$(wc -l < README.md)
[ "$lines" -le 250 ] || fail "README.md: $lines lines (at most 250; results belong in docs/results/)"

# 3. Every study config validates (configs/bench holds bench files, configs/gaits individual gaits).
count=0
while IFS= read -r config; do
  count=$((count + 1))
  if ! out="$("$study" validate "$config" 2>&1)"; then
    fail "$config does not validate: ${out%%$'\n'*}"
  fi
done < <(find configs -name '*.yaml' -not -path 'configs/bench/*' -not -path 'configs/gaits/*' | sort)
[ "$count" -gt 0 ] || fail "no study configs found under configs/"

[ "$failed" -eq 0 ] && echo "lint: ${#lint_files[@]} files, README.md $lines lines, $count configs: ok"
exit "$failed"

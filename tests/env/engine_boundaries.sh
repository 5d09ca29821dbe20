#!/usr/bin/env bash
# env/ by engine: no file outside env/simbody/ (and its tests, tests/env/simbody/) includes a
# Simbody header, none outside env/mujoco/ includes MuJoCo's, and the archives of the shared
# core and of the MuJoCo engine hold no Simbody symbol, defined or referenced.
# Usage: engine_boundaries.sh SOURCE_DIR CORE_ARCHIVE MUJOCO_ARCHIVE
set -u
src="$1"
status=0
sources() {
  find "$src"/env "$src"/problems "$src"/optimizers "$src"/study "$src"/python "$src"/bench \
    "$src"/examples "$src"/tests -type f \( -name '*.h' -o -name '*.cc' -o -name '*.cpp' \) \
    2>/dev/null
}
while IFS= read -r file; do
  case "$file" in "$src"/env/simbody/* | "$src"/tests/env/simbody/*) continue ;; esac
  if grep -qE '^\s*#\s*include\s*[<"](SimTK|simbody/|Simbody)' "$file"; then
    echo "${file#"$src"/}: includes a Simbody header outside env/simbody/"
    status=1
  fi
done < <(sources)
while IFS= read -r file; do
  case "$file" in "$src"/env/mujoco/*) continue ;; esac
  if grep -qE '^\s*#\s*include\s*[<"]mujoco/' "$file"; then
    echo "${file#"$src"/}: includes a MuJoCo header outside env/mujoco/"
    status=1
  fi
done < <(sources)
for archive in "$2" "$3"; do
  symbols="$(nm -A "$archive" | grep -m 3 'SimTK')"
  if [ -n "$symbols" ]; then
    echo "$(basename "$archive") holds Simbody symbols:"
    echo "$symbols"
    status=1
  fi
done
[ "$status" = 0 ] && echo "engine boundaries hold"
exit "$status"

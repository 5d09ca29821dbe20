#!/usr/bin/env bash
# CMakePresets.json offers default, fast-simbody, ci, asan and tsan, and each configures (into a
# temporary folder). fast-simbody needs the NDEBUG Simbody of scripts/build-simbody: without that
# cache its configure must fail saying the prefix holds no finished build (env/simbody/simbody.cmake).
# Usage: tests/lint/presets_test.sh SOURCE_DIR CMAKE
set -uo pipefail
src="${1:?usage: presets_test.sh SOURCE_DIR CMAKE}"
cmake="${2:?}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cd "$src" || exit 2
status=0
listed="$("$cmake" --list-presets=all 2>&1)" || { echo "presets: $listed" >&2; exit 1; }
for preset in default fast-simbody ci asan tsan; do
  grep -q "\"$preset\"" <<< "$listed" || { echo "presets: no preset $preset" >&2; status=1; }
done
for preset in default ci asan tsan; do
  if ! "$cmake" --preset "$preset" -B "$tmp/$preset" > "$tmp/$preset.log" 2>&1; then
    echo "presets: $preset does not configure:" >&2; tail -5 "$tmp/$preset.log" >&2; status=1
  fi
done
if "$src/scripts/build-simbody" --check > /dev/null 2>&1; then
  if ! "$cmake" --preset fast-simbody -B "$tmp/fast" > "$tmp/fast.log" 2>&1; then
    echo "presets: fast-simbody does not configure:" >&2; tail -5 "$tmp/fast.log" >&2; status=1
  fi
elif "$cmake" --preset fast-simbody -B "$tmp/fast" > "$tmp/fast.log" 2>&1 ||
     ! grep -q "no finished build" "$tmp/fast.log"; then
  echo "presets: fast-simbody without the cache did not fail naming it:" >&2
  tail -5 "$tmp/fast.log" >&2; status=1
fi
[ "$status" -eq 0 ] && echo "presets: default, fast-simbody, ci, asan and tsan configure"
exit "$status"

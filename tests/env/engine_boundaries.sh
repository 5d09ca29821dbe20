#!/usr/bin/env bash
# env/ by engine: no file outside env/simbody/ (and its tests, tests/env/simbody/) includes a
# Simbody header, none outside env/mujoco/ includes MuJoCo's, none outside env/bullet/ includes
# Bullet's, and the archives of the shared core and of the MuJoCo and Bullet engines hold no
# Simbody symbol, defined or referenced.
# Usage: engine_boundaries.sh SOURCE_DIR ARCHIVE...
set -u
src="$1"
status=0
sources() {
  find "$src"/env "$src"/problems "$src"/optimizers "$src"/study "$src"/python "$src"/bench \
    "$src"/examples "$src"/tests -type f \( -name '*.h' -o -name '*.cc' -o -name '*.cpp' \) \
    2>/dev/null
}
# check_includes ENGINE PATTERN ALLOWED_PREFIX...: no file outside the prefixes includes a header
# matching PATTERN.
check_includes() {
  local engine="$1" pattern="$2"
  shift 2
  while IFS= read -r file; do
    local allowed=0 prefix
    for prefix in "$@"; do
      case "$file" in "$src/$prefix"*) allowed=1 ;; esac
    done
    [ "$allowed" = 1 ] && continue
    if grep -qE "^\s*#\s*include\s*[<\"]($pattern)" "$file"; then
      echo "${file#"$src"/}: includes a $engine header outside env/${1#env/}"
      status=1
    fi
  done < <(sources)
}
check_includes Simbody 'SimTK|simbody/|Simbody' env/simbody/ tests/env/simbody/
check_includes MuJoCo 'mujoco/' env/mujoco/
check_includes Bullet \
  'btBulletDynamicsCommon|btBulletCollisionCommon|BulletDynamics/|BulletCollision/|LinearMath/' \
  env/bullet/
shift
for archive in "$@"; do
  symbols="$(nm -A "$archive" | grep -m 3 'SimTK')"
  if [ -n "$symbols" ]; then
    echo "$(basename "$archive") holds Simbody symbols:"
    echo "$symbols"
    status=1
  fi
done
[ "$status" = 0 ] && echo "engine boundaries hold"
exit "$status"

# Sourced by scripts/reliability and scripts/sanitize: selections of tests by name that fail
# when a name no longer matches, instead of running a little less or nothing (gtest passes an
# empty --gtest_filter selection, ctest one without --no-tests=error).

# Runs a gtest binary on a filter once each of its ':'-separated patterns selects a test.
gtest_selected() {  # binary, filter
  local pattern n
  for pattern in ${2//:/ }; do
    n="$("$1" --gtest_list_tests --gtest_filter="$pattern" | grep -c '^  ' || true)"
    if [ "$n" = 0 ]; then
      echo "walkopt: $(basename "$1") has no test matching $pattern" >&2
      return 1
    fi
    echo "$(basename "$1"): $n test(s) match $pattern"
  done
  "$1" --gtest_filter="$2"
}

# Fails unless each '|'-separated alternative of a ctest -R regex matches a test in build dir.
ctest_each_selected() {  # build dir, regex
  local alt n
  for alt in ${2//|/ }; do
    n="$(cd "$1" && ctest -N -R "$alt" | sed -n 's/^Total Tests: //p')"
    if [ "${n:-0}" = 0 ]; then
      echo "walkopt: no test in $1 matches $alt" >&2
      return 1
    fi
  done
}

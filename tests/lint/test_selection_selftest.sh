#!/usr/bin/env bash
# The name selections of scripts/reliability and scripts/sanitize (scripts/test-selection.sh)
# against the real test binaries: a selection whose tests exist runs, a renamed pattern fails.
#   test_selection_selftest.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
source "$1/scripts/test-selection.sh"
build="$2"
bin="$build/tests/optimizers_tests"
failures=0
expect() {  # expected status (0 or 1), what, command...
  local want="$1" what="$2" got=0
  shift 2
  "$@" > /dev/null 2>&1 || got=1
  if [ "$got" = "$want" ]; then echo "ok   $what"; else echo "FAIL $what"; failures=$((failures + 1)); fi
}
expect 0 "gtest filter whose patterns all select tests runs them" \
  gtest_selected "$bin" 'OptimizeResultTest.*:LoopEvaluatorTest.ObserverStopAndTargetAreFlags'
expect 1 "a renamed gtest pattern fails" gtest_selected "$bin" 'OptimizeResultTezt.*'
expect 1 "one renamed pattern among real ones fails" \
  gtest_selected "$bin" 'OptimizeResultTest.*:LoopEvaluatorTest.ObserverStopAndTargetAreFlagz'
expect 0 "ctest alternatives that all match pass" ctest_each_selected "$build" 'CtestProperties|DocTestNames'
expect 1 "a renamed ctest alternative fails" ctest_each_selected "$build" 'CtestProperties|DocTestNamez'
[ "$failures" = 0 ] && echo "test selection: all checks passed" || echo "$failures check(s) failed"
exit $((failures > 0))

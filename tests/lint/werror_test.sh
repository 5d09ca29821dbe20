#!/usr/bin/env bash
# With WALKOPT_WERROR=ON (as CI builds) a planted warning fails the build; without it the same
# file builds, and a clean file builds either way. A small project takes the flags from
# cmake/WalkoptWarnings.cmake, as the top-level CMakeLists.txt does.
# Usage: tests/lint/werror_test.sh SOURCE_DIR CMAKE CXX_COMPILER
set -uo pipefail
src="${1:?usage: werror_test.sh SOURCE_DIR CMAKE CXX_COMPILER}"
cmake="${2:?}"
cxx="${3:?}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/probe"
cat > "$tmp/probe/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.22)
project(werror_probe LANGUAGES CXX)
include("$src/cmake/WalkoptWarnings.cmake")
add_library(probe STATIC \${PROBE_SOURCE})
CMAKE
printf 'int Clean(int x) { return x + 1; }\n' > "$tmp/probe/clean.cc"
printf 'int Planted(int x) {\n  int unused = x;\n  return 0;\n}\n' > "$tmp/probe/warning.cc"
status=0
build() {  # build NAME WERROR SOURCE: 0 when it builds; output in $tmp/NAME.log
  "$cmake" -S "$tmp/probe" -B "$tmp/$1" -DCMAKE_CXX_COMPILER="$cxx" -DWALKOPT_WERROR="$2" \
    -DPROBE_SOURCE="$tmp/probe/$3" > "$tmp/$1.log" 2>&1 &&
    "$cmake" --build "$tmp/$1" >> "$tmp/$1.log" 2>&1
}
if build werror_warning ON warning.cc; then
  echo "werror_test: a warning built with WALKOPT_WERROR=ON" >&2; status=1
elif ! grep -q "Werror=unused-variable" "$tmp/werror_warning.log"; then
  echo "werror_test: the build failed, but not on the planted warning:" >&2
  tail -5 "$tmp/werror_warning.log" >&2; status=1
fi
if ! build plain_warning OFF warning.cc; then
  echo "werror_test: a warning failed the build without WALKOPT_WERROR" >&2; status=1
elif ! grep -q "Wunused-variable" "$tmp/plain_warning.log"; then
  echo "werror_test: no -Wall warning for the planted unused variable" >&2; status=1
fi
if ! build werror_clean ON clean.cc; then
  echo "werror_test: a clean file failed with WALKOPT_WERROR=ON:" >&2
  tail -5 "$tmp/werror_clean.log" >&2; status=1
fi
[ "$status" -eq 0 ] && echo "werror_test: a planted warning fails the build under WALKOPT_WERROR"
exit "$status"

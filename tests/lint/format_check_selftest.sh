#!/usr/bin/env bash
# format_check.sh passes a formatted file and fails on an unformatted one, naming it.
# Usage: tests/lint/format_check_selftest.sh FORMAT_CHECK CLANG_FORMAT STYLE_FILE
set -uo pipefail
check="${1:?}"
tool="${2:?}"
style="${3:?}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
status=0
cp "$style" "$tmp/.clang-format"
printf 'int Add(int a, int b) { return a + b; }\n' > "$tmp/good.cc"
if ! err="$("$check" "$tmp" "$tool" 2>&1)"; then
  echo "selftest: a formatted file failed: $err" >&2; status=1
fi
printf 'int  Sub( int a,int b ){return a-b;}\n' > "$tmp/bad.cc"
if err="$("$check" "$tmp" "$tool" 2>&1)"; then
  echo "selftest: an unformatted file passed" >&2; status=1
elif ! grep -q "bad.cc is not clang-formatted" <<< "$err"; then
  echo "selftest: expected bad.cc named in: $err" >&2; status=1
fi
exit "$status"

#!/usr/bin/env bash
# Every tracked C++ file is as clang-format (Debian's clang-format-14, package clang-format)
# formats it under the root .clang-format. Fix with: clang-format -i FILE
# Usage: tests/lint/format_check.sh SOURCE_DIR [CLANG_FORMAT]
set -uo pipefail
src="${1:?usage: format_check.sh SOURCE_DIR [CLANG_FORMAT]}"
tool="${2:-clang-format}"
if ! command -v "$tool" >/dev/null 2>&1; then
  echo "format_check: $tool not found (Debian package clang-format; scripts/install-deps)" >&2
  exit 2
fi
cd "$src" || exit 2
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cc' '*.h' '*.cpp' '*.hpp')
else
  mapfile -t files < <(find . -path ./build -prune -o -type f \
                         \( -name '*.cc' -o -name '*.h' -o -name '*.cpp' -o -name '*.hpp' \) \
                         -print | sed 's|^\./||' | sort)
fi
[ "${#files[@]}" -gt 0 ] || { echo "format_check: no C++ files under $src" >&2; exit 2; }
# One clang-format run for all files; it names each unformatted one as FILE:LINE:COL: error.
failed=0
out="$("$tool" --style=file --dry-run --Werror "${files[@]}" 2>&1)" || failed=1
while IFS= read -r f; do
  echo "format_check: $f is not clang-formatted (clang-format -i $f)" >&2
done < <(grep -oE '^[^:[:space:]]+:[0-9]+:[0-9]+: error' <<< "$out" | cut -d: -f1 | sort -u)
if [ "$failed" -ne 0 ] && ! grep -qE ': error' <<< "$out"; then
  echo "format_check: $tool failed: ${out%%$'\n'*}" >&2
fi
[ "$failed" -eq 0 ] && echo "format_check: ${#files[@]} files formatted"
exit "$failed"

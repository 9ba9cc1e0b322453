#!/usr/bin/env bash
# Formats fcomb's C++ with the committed .clang-format (clang-format 14, Debian's clang-format-14), or with
# --check only reports the files that differ (exit 1) without changing them. Exit 2: no clang-format.
set -euo pipefail
cd "$(dirname "$0")/.."
cf=$(command -v clang-format-14 || command -v clang-format || true)
[ -n "$cf" ] || { echo "format: error: clang-format-14 not found (run tools/setup.sh)" >&2; exit 2; }
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
if [ "${1:-}" = "--check" ]; then
  "$cf" --style=file --dry-run --Werror "${files[@]}" 2>/tmp/format.$$ || {
    grep -o '^[^:]*:[0-9]*' /tmp/format.$$ | cut -d: -f1 | sort -u | sed 's/^/format: needs formatting: /' >&2
    rm -f /tmp/format.$$
    exit 1
  }
  rm -f /tmp/format.$$
  echo "format: ${#files[@]} files clean"
else
  "$cf" --style=file -i "${files[@]}"
fi

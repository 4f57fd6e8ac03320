#!/usr/bin/env bash
# Fails when a tracked C++ file is not formatted with the checked-in
# .clang-format. Fix with: clang-format -i $(git ls-files '*.h' '*.cpp')
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.h' '*.cpp')
if ! clang-format --dry-run --Werror "${files[@]}" 2>/tmp/clang-format.$$; then
  grep -o '^[^:]*:[0-9]*' /tmp/clang-format.$$ | sort -u -t: -k1,1 | head -20 >&2
  rm -f /tmp/clang-format.$$
  echo "check_format: files above differ from .clang-format; run clang-format -i on them" >&2
  exit 1
fi
rm -f /tmp/clang-format.$$
echo "check_format: ${#files[@]} files formatted"

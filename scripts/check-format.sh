#!/usr/bin/env bash
# Fails when a C++ file differs from what clang-format (.clang-format) makes of
# it. Run `bash scripts/check-format.sh --fix` to reformat in place.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.h' '*.cpp')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
else
  clang-format --dry-run --Werror "${files[@]}"
  echo "clang-format: ${#files[@]} files formatted"
fi

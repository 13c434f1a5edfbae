#!/usr/bin/env bash
# Fails, listing the files, when any tracked C++ file differs from clang-format's
# output. Usage: scripts/check-format.sh [clang-format binary]; run from the repo root.
set -euo pipefail
fmt=${1:-clang-format}
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp' '*.h' 2>/dev/null || find . -name '*.[ch]pp' -not -path './build/*')
existing=()
for f in "${files[@]}"; do [ -f "$f" ] && existing+=("$f"); done
files=("${existing[@]}")
bad=()
# One clang-format run for all files; only when it fails, find which ones.
if ! "$fmt" --dry-run --Werror --style=file "${files[@]}" >/dev/null 2>&1; then
  for f in "${files[@]}"; do
    if ! "$fmt" --dry-run --Werror --style=file "$f" >/dev/null 2>&1; then bad+=("$f"); fi
  done
fi
if [ ${#bad[@]} -gt 0 ]; then
  echo "clang-format: ${#bad[@]} file(s) need formatting (run: $fmt -i FILE):"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "clang-format: ${#files[@]} files clean"

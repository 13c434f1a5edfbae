#!/usr/bin/env bash
# Fails when a C++ file of the project is over the line limit (500 by default): a file
# that long holds two rooms a reader would want apart (docs/layout.md).
set -euo pipefail
cd "$(dirname "$0")/.."
limit="${1:-500}"
list_sources() {
  if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
    git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp' '*.h'
  else
    find . -path ./build -prune -o \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -print
  fi
}
over=$(list_sources | xargs -r wc -l | awk -v limit="$limit" '$2 != "total" && $1 > limit { print "  " $2 ": " $1 " lines" }')
if [ -n "$over" ]; then
  echo "files over $limit lines (split them where a reader would see two rooms):"
  echo "$over"
  exit 1
fi
echo "no C++ file over $limit lines"

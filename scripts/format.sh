#!/usr/bin/env bash
# Formats every C++ file of the project in place with clang-format (.clang-format).
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp' '*.h' | xargs -r "${1:-clang-format}" -i

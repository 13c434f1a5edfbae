#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test: the Release build (-Werror)
# and the ASan+UBSan build. This is the README's test command and what .ci/run calls.
#   scripts/run-tests.sh            both builds
#   TANDEM_SKIP_ASAN=1 scripts/run-tests.sh   Release only (a quicker local loop)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)

echo "== Release build and tests"
cmake --preset release
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs"

if [ "${TANDEM_SKIP_ASAN:-0}" != 1 ]; then
  echo "== ASan + UBSan build and tests"
  cmake --preset asan
  cmake --build --preset asan -j "$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    ctest --preset asan -j "$jobs"
fi

#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test: the Release build (-Werror),
# the ASan+UBSan build, then every fuzz target for a short time on its seed corpus
# (clang-14 + libFuzzer), so that a parser or planner change that brings back a crash
# fails. This is the README's test command and what .ci/run calls.
#   scripts/run-tests.sh                        all three
#   TANDEM_SKIP_ASAN=1 scripts/run-tests.sh     no sanitizer build (a quicker local loop)
#   TANDEM_FUZZ_SECONDS=0 scripts/run-tests.sh  no fuzzing (default: 30 s per target)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)
fuzz_seconds=${TANDEM_FUZZ_SECONDS:-30}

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

if [ "$fuzz_seconds" != 0 ]; then
  echo "== Fuzzing each target for ${fuzz_seconds} s"
  scripts/fuzz.sh all "$fuzz_seconds"
fi

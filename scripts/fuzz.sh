#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 under ASan+UBSan and runs one or all of
# them for a given time. Findings (crash-*, leak-*, timeout-*) land in build/fuzz/findings/.
#   scripts/fuzz.sh [TARGET|all] [SECONDS]     e.g. scripts/fuzz.sh action_sequence 600
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:-all}
seconds=${2:-60}
targets=(action_sequence site_loader tree_xml script instruction tree_lifter pcd)
[ "$target" = all ] || targets=("$target")

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target "${targets[@]/%/_fuzzer}"

status=0
for t in "${targets[@]}"; do
  corpus=build/fuzz/corpus/$t
  findings=build/fuzz/findings/$t
  mkdir -p "$corpus" "$findings"
  echo "== fuzzing $t for ${seconds}s (corpus $corpus, seeds fuzz/corpus/$t)"
  # Fuzzers run from the repo root: the plan checker loads assets/sites/paper_site.json.
  if ! ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      "build/fuzz/fuzz/${t}_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=65536 -artifact_prefix="$findings/" -print_final_stats=1 \
      "$corpus" "fuzz/corpus/$t"; then
    echo "== $t: FOUND A PROBLEM, see $findings/"
    status=1
  fi
done
exit $status

#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 under ASan+UBSan and runs one or all of
# them for a given time. Findings (crash-*, leak-*, timeout-*) land in build/fuzz/findings/.
#   scripts/fuzz.sh [TARGET|all] [SECONDS]     e.g. scripts/fuzz.sh action_sequence 600
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:-all}
seconds=${2:-60}
targets=(action_sequence site_loader tree_xml script instruction tree_lifter pcd llm_reply
  instruction_corpus can_frames replay)
[ "$target" = all ] || targets=("$target")

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target "${targets[@]/%/_fuzzer}"

# Each target's output (libFuzzer's progress and PCL's warnings about broken files) goes
# to build/fuzz/logs/TARGET.log; a target that fails prints its log's end and its
# finding here, and the summary at the end names every target, so the last lines of a
# CI log say what broke and how to replay it.
mkdir -p build/fuzz/logs
status=0
summary=()
for t in "${targets[@]}"; do
  corpus=build/fuzz/corpus/$t
  findings=build/fuzz/findings/$t
  log=build/fuzz/logs/$t.log
  mkdir -p "$corpus" "$findings"
  echo "== fuzzing $t for ${seconds}s (corpus $corpus, seeds fuzz/corpus/$t, log $log)"
  # Fuzzers run from the repo root: the plan checker loads assets/sites/paper_site.json.
  if ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      "build/fuzz/fuzz/${t}_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=65536 -artifact_prefix="$findings/" -print_final_stats=1 \
      "$corpus" "fuzz/corpus/$t" >"$log" 2>&1; then
    summary+=("$t: ok, $(grep -m1 -o 'Done [0-9]* runs' "$log" || echo 'no run count')")
  else
    status=1
    echo "== $t: FOUND A PROBLEM; the end of $log:"
    grep -v -e '^#[0-9]' -e '^\[pcl::' "$log" | tail -n 60
    for f in "$findings"/*; do
      [ -f "$f" ] || continue
      echo "== finding $f ($(stat -c %s "$f") bytes); replay: build/fuzz/fuzz/${t}_fuzzer $f"
      [ "$(stat -c %s "$f")" -le 4096 ] && { echo "base64:"; base64 -w 100 "$f"; }
    done
    summary+=("$t: FAILED (see above)")
  fi
done
echo "== fuzzing summary"
printf '  %s\n' "${summary[@]}"
exit $status

#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz in the clang build of scripts/sanitize.sh
# (docs/fuzzing.md) and runs each in turn, one process, for a bounded time on its corpus;
# fails on any crash, leak, timeout or round-trip failure.
# Usage: scripts/fuzz.sh [seconds per harness, default 30]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
build=build-sanitize
harnesses=(automaton_json gen_format tct_ads umdes_fsm synthesis_problem scenario)
scripts/sanitize.sh "${harnesses[@]/#/fuzz_}"
# The corpora live in the build folder, so that runs after the first start from what
# earlier runs found; the seeds are copied in again each time.
python3 scripts/fuzz_seeds.py "$build/corpus"
for harness in "${harnesses[@]}"; do
  mkdir -p "$build/findings/$harness"
  echo "fuzzing $harness for ${seconds} s" >&2
  "$build/tests/fuzz/fuzz_$harness" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/findings/$harness/" "$build/corpus/$harness" \
    2>"$build/findings/$harness/log" || {
    tail -n 60 "$build/findings/$harness/log" >&2
    echo "fuzz_$harness failed; the input is in $build/findings/$harness/" >&2
    exit 1
  }
  grep -E "^stat::|DONE" "$build/findings/$harness/log" >&2
done

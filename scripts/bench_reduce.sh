#!/usr/bin/env bash
# Supervisor reduction benchmark (docs/benchmarks.md): builds Release, synthesises the
# supervisors of the specs/des problems and of series of the scalable families of
# bench/generate_families.cpp, and times `des reduce` on each (fastest of REPEAT runs).
# Every reduced supervisor is checked with `des check control-equivalent`; the script
# fails when one is not equivalent, or when the 10^4-state target misses 10 s.
# Prints a Markdown table row per instance.
#
# usage: scripts/bench_reduce.sh [specs|transfer-line|shared-resource|philosophers|targets...]
#        (default: all)
# environment: BUILD_DIR (default build), REPEAT (default 3), TMPDIR
set -euo pipefail
cd "$(dirname "$0")/.."
sets=("$@")
[ ${#sets[@]} -gt 0 ] || sets=(specs transfer-line shared-resource philosophers targets)

. scripts/bench_common.sh

echo "| problem | supervisor states | reduced states | merge tests | merges |" \
     "reduction ms | command ms | control-equivalent |"
echo "|---|--:|--:|--:|--:|--:|--:|---|"

# run LABEL PROBLEM_JSON: synthesise, reduce REPEAT times, check; sets reduction_ms.
run() {
  local label=$1 problem=$2 dir
  dir=$(dirname "$problem")
  "$des" synth "$problem" -o "$work/sup.json"
  local plants
  plants=$(tr -d '\n' <"$problem" | sed -n 's/.*"plant": *\[\([^]]*\)\].*/\1/p' | tr -d ' "' |
           tr ',' '\n' | sed "s|^|$dir/|" | paste -sd, -)
  local best="" best_stats=""
  for _ in $(seq "$repeat"); do
    local stats ms
    stats=$("$des" reduce --plant "$plants" --supervisor "$work/sup.json" -o "$work/red.json" --stats)
    ms=$(field reduction_ms "$stats")
    if [ -z "$best" ] || awk -v a="$ms" -v b="$best" 'BEGIN { exit !(a < b) }'; then
      best=$ms best_stats=$stats
    fi
  done
  local verdict=yes
  "$des" check control-equivalent --plant "$plants" --supervisor "$work/sup.json" \
    --reduced "$work/red.json" >/dev/null || verdict=NO
  awk -v l="$label" -v s="$(field supervisor_states "$best_stats")" \
      -v r="$(field states "$best_stats")" -v t="$(field merge_tests "$best_stats")" \
      -v m="$(field merges "$best_stats")" -v ms="$best" -v all="$(field time_ms "$best_stats")" \
      -v v="$verdict" 'BEGIN {
    printf "| %s | %.0f | %.0f | %.0f | %.0f | %.1f | %.1f | %s |\n", l, s, r, t, m, ms, all, v }'
  reduction_ms=$best
  if [ "$verdict" != yes ]; then
    echo "error: $label: the reduced supervisor is not control-equivalent" >&2
    exit 1
  fi
}

family() {
  local name=$1; shift
  local dir=$work/$name-${*// /-}
  "$generate" "$name" "$dir" "$@" >/dev/null
  run "$name $*" "$dir/problem.json"
  rm -rf "$dir"
}

for set in "${sets[@]}"; do
  case $set in
    specs)
      for p in small_factory/problem.json small_factory/forbid_both_down.json \
               transfer_line/problem.json; do
        run "specs/des/$p" "specs/des/$p"
      done ;;
    transfer-line)  # 2 (2K+1)^(N-1) supervisor states
      for n in 3 4 5 6; do family transfer-line "$n" 2; done
      family transfer-line 5 3
      family transfer-line 5 4 ;;
    shared-resource)
      for n in 6 8 10 12; do family shared-resource "$n" 4; done ;;
    philosophers)  # about 2.4^N supervisor states
      for n in 6 8 10 11; do family philosophers "$n"; done ;;
    targets)  # a supervisor of more than 10^4 states, and the slowest family, in 10 s
      for instance in "transfer-line 5 4" "philosophers 11"; do
        # shellcheck disable=SC2086
        family $instance
        if awk -v ms="$reduction_ms" 'BEGIN { exit !(ms > 10000) }'; then
          echo "error: target missed: $instance took $reduction_ms ms (bound 10000 ms)" >&2
          exit 1
        fi
      done ;;
    *) echo "unknown set: $set" >&2; exit 2 ;;
  esac
done

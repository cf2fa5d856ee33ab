#!/usr/bin/env bash
# Synthesis benchmark (docs/benchmarks.md): builds Release, generates geometric series of
# the scalable families of bench/generate_families.cpp and times `des synth` end to end
# (read, compose, synthesise, write the supervisor) under /usr/bin/time -v, keeping the
# fastest of REPEAT runs. Prints a Markdown table row per instance and fails when a
# supervisor differs from its closed form. `targets` runs the three target instances and
# fails when one misses its time or memory bound.
#
# usage: scripts/bench_synth.sh [FAMILY...]   (shared-resource, transfer-line,
#                                              philosophers, targets; default: all)
# environment: BUILD_DIR (default build), REPEAT (default 3), TMPDIR (instances and
#              supervisors are written there; the largest supervisor takes 2 GB)
set -euo pipefail
cd "$(dirname "$0")/.."
families=("$@")
[ ${#families[@]} -gt 0 ] || families=(shared-resource transfer-line philosophers targets)

. scripts/bench_common.sh

# "states transitions" of the supervisor from the closed forms of docs/benchmarks.md.
expected() {
  local family=$1 n=$2 k=${3:-0}
  case $family in
    shared-resource)  # j <= K busy users, each waiting or using: C(N,j) 2^j states
      awk -v n="$n" -v k="$k" 'BEGIN {
        c = 1; s = 0; t = 0
        for (j = 0; j <= k && j <= n; j++) {
          states = c * 2 ^ j; s += states
          t += states * (j + (j < k ? n - j : 0))  # busy users move; idle ones may request
          c = c * (n - j) / (j + 1)
        }
        printf "%.0f %.0f\n", s, t }' ;;
    transfer-line)  # per buffer i, (M_i working, parts in B_i) with parts + working <= K
      awk -v n="$n" -v k="$k" 'BEGIN {
        S = 2 * k + 1
        states = 2 * S ^ (n - 1)
        finish = 2 * k * S ^ (n - 2) * (n - 1) + S ^ (n - 1)
        start = 2 * k * S ^ (n - 2) + 2 * k * (2 * k - 1) * S ^ (n - 3) * (n - 2) \
                + (2 * k - 1) * S ^ (n - 2)
        printf "%.0f %.0f\n", states, finish + start }' ;;
    philosophers)  # cyclic words over think/left/eating, eating never followed by a fork
                   # taker; less the deadlock (all hold a left fork) and its N in-edges
      awk -v n="$n" 'BEGIN {
        # A[a][b]: philosopher b may follow a (0 think, 1 has_left, 2 eating)
        for (a = 0; a < 3; a++) for (b = 0; b < 3; b++) A[a, b] = (a == 2 && b > 0) ? 0 : 1
        for (a = 0; a < 3; a++) for (b = 0; b < 3; b++) P[a, b] = (a == b)
        for (i = 0; i < n - 2; i++) {
          for (a = 0; a < 3; a++) for (b = 0; b < 3; b++) {
            x = 0; for (c = 0; c < 3; c++) x += P[a, c] * A[c, b]; Q[a, b] = x }
          for (a = 0; a < 3; a++) for (b = 0; b < 3; b++) P[a, b] = Q[a, b]
        }
        states = 0; enabled = 0  # enabled: words whose philosopher 0 can move
        for (z = 0; z < 3; z++) for (a = 0; a < 3; a++) for (b = 0; b < 3; b++) {
          words = A[z, a] * A[a, b] * P[b, z]
          states += words
          if ((a == 0 && z != 2) || (a == 1 && b == 0) || a == 2) enabled += words
        }
        printf "%.0f %.0f\n", states - 1, n * enabled - n }' ;;
  esac
}

echo "| family | params | product states | product transitions | supervisor states |" \
     "supervisor transitions | wall ms | peak RSS MiB | ns / product transition |" \
     "bytes / product transition |"
echo "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|"

# Sets wall_ms and rss_mib of the fastest run, and prints its table row.
run() {
  local family=$1; shift
  local dir=$work/$family-${*// /-}
  "$generate" "$family" "$dir" "$@"
  fastest "$des" synth "$dir/problem.json" -o "$dir/sup.json" --stats
  local best_stats=$best_out
  rm -rf "$dir"
  local ps pt ss st
  ps=$(field product_states "$best_stats") pt=$(field product_transitions "$best_stats")
  ss=$(field states "$best_stats") st=$(field transitions "$best_stats")
  wall_ms=$(awk -v w="$best_wall" 'BEGIN { printf "%.0f", w * 1000 }')
  rss_mib=$(awk -v r="$best_rss" 'BEGIN { printf "%.0f", r / 1024 }')
  awk -v f="$family" -v p="$*" -v ps="$ps" -v pt="$pt" -v ss="$ss" -v st="$st" \
      -v ms="$wall_ms" -v rss="$best_rss" 'BEGIN {
    printf "| %s | %s | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f |\n",
           f, p, ps, pt, ss, st, ms, rss / 1024, ms * 1e6 / pt, rss * 1024 / pt }'
  local want_states want_transitions
  read -r want_states want_transitions <<<"$(expected "$family" "$@")"
  if [ "$ss" != "$want_states" ] || [ "$st" != "$want_transitions" ]; then
    echo "error: $family $*: the supervisor has $ss states and $st transitions;" \
         "the closed form says $want_states and $want_transitions" >&2
    exit 1
  fi
}

# Runs an instance and fails unless it took at most MS milliseconds and MIB MiB (0: any).
target() {
  local ms=$1 mib=$2; shift 2
  run "$@"
  if [ "$wall_ms" -gt "$ms" ] || { [ "$mib" -gt 0 ] && [ "$rss_mib" -gt "$mib" ]; }; then
    echo "error: target missed: $* took $wall_ms ms and $rss_mib MiB" \
         "(bound $ms ms, ${mib} MiB)" >&2
    exit 1
  fi
}

for family in "${families[@]}"; do
  case $family in
    shared-resource)  # the unconstrained plant has 3^N states and N 3^N transitions
      for n in 9 10 11 12 13; do run shared-resource "$n" 3; done
      for k in 1 2 4 6 13; do run shared-resource 13 "$k"; done ;;
    transfer-line)  # the supervisor grows by 2K+1 per machine
      for n in 5 6 7 8 9; do run transfer-line "$n" 3; done
      for n in 9 11 13 15; do run transfer-line "$n" 1; done ;;
    philosophers)  # about 2.4^N states
      for n in 10 12 14 16 18; do run philosophers "$n"; done ;;
    targets)
      target 1000 450 shared-resource 13 3   # plant: 1.6 million states, 20.7 million transitions
      target 2000 450 transfer-line 8 3      # supervisor: 1.6 million states, 10.1 million transitions
      target 10000 0 transfer-line 9 3 ;;    # supervisor: 11.5 million states
    *) echo "unknown family: $family" >&2; exit 2 ;;
  esac
done

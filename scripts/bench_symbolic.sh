#!/usr/bin/env bash
# Symbolic engine benchmark (docs/benchmarks.md, "Symbolic synthesis"): builds Release,
# generates the scalable families of bench/families.h and times `des synth` end to end
# (read, encode, synthesise, write the guards, or the supervisor for the explicit
# engine) under /usr/bin/time -v, fastest of REPEAT runs, each bounded by LIMIT seconds.
# Prints Markdown rows and fails when a supervisor differs from its closed form.
#
# usage: scripts/bench_symbolic.sh [SERIES...]
#   growth     each family as N grows (FORCE order, chaining)
#   orders     input order against FORCE
#   schedules  breadth-first against chaining
#   crossover  explicit, symbolic and auto side by side where both engines run, each
#              computing the supervisor and its --stats, writing nothing
#   targets    transfer line 20 3, shared resource 40 10, philosophers 64 within 10 s
#              (the transfer line also within 1 GiB)
# environment: BUILD_DIR (default build), REPEAT (default 3), LIMIT (default 120)
set -euo pipefail
cd "$(dirname "$0")/.."
series=("$@")
[ ${#series[@]} -gt 0 ] || series=(growth orders schedules crossover targets)
limit=${LIMIT:-120}

. scripts/bench_common.sh

# The supervisor's state count from the closed forms of docs/benchmarks.md, exactly.
expected() {
  /usr/bin/python3 - "$@" <<'PY'
import sys
from math import comb
family, n = sys.argv[1], int(sys.argv[2])
k = int(sys.argv[3]) if len(sys.argv) > 3 else 0
if family == "transfer-line":
    print(2 * (2 * k + 1) ** (n - 1))
elif family == "shared-resource":
    print(sum(comb(n, j) * 2 ** j for j in range(min(k, n) + 1)))
else:  # cyclic words over think/has_left/eating, eating never before a fork taker, less the deadlock
    allowed = [[0 if (a == 2 and b > 0) else 1 for b in range(3)] for a in range(3)]
    power = [[int(a == b) for b in range(3)] for a in range(3)]
    for _ in range(n):
        power = [[sum(power[a][c] * allowed[c][b] for c in range(3)) for b in range(3)] for a in range(3)]
    print(sum(power[a][a] for a in range(3)) - 1)
PY
}

echo "| family | params | engine | order | schedule | supervisor states | wall ms | time_ms | peak BDD nodes | peak RSS MiB |"
echo "|---|---|---|---|---|--:|--:|--:|--:|--:|"

# run FAMILY "PARAMS" ENGINE [des synth options...]: sets wall_ms and rss_mib of the
# fastest run and prints its row.
run() {
  local family=$1 params=$2 engine=$3; shift 3
  local dir=$work/$family-${params// /-}
  [ -d "$dir" ] || "$generate" "$family" "$dir" $params
  # The guards, or the supervisor as an automaton for the explicit engine; where the
  # engines are compared (OUTPUT=none), no output but the statistics.
  local output=(--guards "$dir/g.json")
  [ "$engine" != explicit ] || output=(-o "$dir/sup.json")
  [ "${OUTPUT:-}" != none ] || output=()
  if ! fastest timeout "$limit" "$des" synth "$dir/problem.json" --engine "$engine" ${output[@]+"${output[@]}"} \
                --stats "$@" 2>/dev/null; then
    echo "| $family | $params | $engine | ${order:-force} | ${schedule:-chaining} | - | > ${limit}000 | - | - |"
    wall_ms=$((limit * 1000)) rss_mib=0
    return
  fi
  rm -f "$dir/sup.json" "$dir/g.json"
  local best_stats=$best_out
  local states nodes used
  states=$(sed -n 's/.*"supervisor_states":"\{0,1\}\([0-9]*\).*/\1/p' <<<"$best_stats")
  nodes=$(field bdd_nodes_peak "$best_stats")
  used=$(field engine "$best_stats")
  wall_ms=$(awk -v w="$best_wall" 'BEGIN { printf "%.0f", w * 1000 }')
  rss_mib=$(awk -v r="$best_rss" 'BEGIN { printf "%.0f", r / 1024 }')
  # time_ms is the command's own clock (--stats), finer than /usr/bin/time's 10 ms.
  echo "| $family | $params | $engine${used:+ ($used)} | ${order:-force} | ${schedule:-chaining} | $states |" \
       "$wall_ms | $(field time_ms "$best_stats") | ${nodes:--} | $rss_mib |"
  local want
  want=$(expected "$family" $params)
  if [ "$states" != "$want" ]; then
    echo "error: $family $params: the supervisor has $states states; the closed form says $want" >&2
    exit 1
  fi
}

# Runs an instance symbolically and fails unless it took at most MS milliseconds and MIB
# MiB (0: any).
target() {
  local ms=$1 mib=$2 family=$3 params=$4
  run "$family" "$params" symbolic
  if [ "$wall_ms" -gt "$ms" ] || { [ "$mib" -gt 0 ] && [ "$rss_mib" -gt "$mib" ]; }; then
    echo "error: target missed: $family $params took $wall_ms ms and $rss_mib MiB" \
         "(bound $ms ms, ${mib} MiB)" >&2
    exit 1
  fi
}

for s in "${series[@]}"; do
  case $s in
    growth)
      for n in 5 10 15 20 25; do run transfer-line "$n 3" symbolic; done
      for n in 10 20 30 40 50; do run shared-resource "$n 10" symbolic; done
      for n in 8 16 32 64 96 128; do run philosophers "$n" symbolic; done ;;
    orders)
      for n in 6 8 10; do order=given run transfer-line "$n 3" symbolic --bdd-order given; done
      for n in 6 8 10; do run transfer-line "$n 3" symbolic; done
      for n in 10 20; do order=given run shared-resource "$n 10" symbolic --bdd-order given; done
      for n in 10 20; do run shared-resource "$n 10" symbolic; done
      for n in 8 16 32; do order=given run philosophers "$n" symbolic --bdd-order given; done
      for n in 8 16 32; do run philosophers "$n" symbolic; done ;;
    schedules)
      for n in 8 10 12; do schedule=breadth-first run transfer-line "$n 3" symbolic --bdd-schedule breadth-first; done
      for n in 8 10 12; do run transfer-line "$n 3" symbolic; done
      for n in 20 40; do schedule=breadth-first run shared-resource "$n 10" symbolic --bdd-schedule breadth-first; done
      for n in 20 40; do run shared-resource "$n 10" symbolic; done
      for n in 16 32 64; do schedule=breadth-first run philosophers "$n" symbolic --bdd-schedule breadth-first; done
      for n in 16 32 64; do run philosophers "$n" symbolic; done ;;
    crossover)  # the engines compute the supervisor and its sizes, and write nothing
      for n in 3 4 5 6 7 8 9; do
        for engine in explicit symbolic auto; do OUTPUT=none run transfer-line "$n 3" "$engine"; done
      done
      for n in 4 6 8 10 12 14 16 18; do
        for engine in explicit symbolic auto; do OUTPUT=none run philosophers "$n" "$engine"; done
      done
      for n in 5 7 9 11 13; do
        for engine in explicit symbolic auto; do OUTPUT=none run shared-resource "$n 3" "$engine"; done
      done ;;
    targets)
      target 10000 1024 transfer-line "20 3"  # supervisor: 2.3e16 states
      target 10000 0 shared-resource "40 10"
      target 10000 0 philosophers 64 ;;
    *) echo "unknown series: $s" >&2; exit 2 ;;
  esac
done

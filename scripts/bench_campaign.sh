#!/usr/bin/env bash
# Flight campaign (docs/benchmarks.md, "A campaign of flights"): builds Release, runs
# des_bench_campaign once, keeps its report and draws the figure with
# scripts/plot_campaign.py, then prints one line of the figures. Fails when a flight
# fails, after writing the report and the figure all the same.
#
# usage: scripts/bench_campaign.sh [FLIGHTS [THREADS [SCENARIO [SEED]]]]
#        (default 1000 flights, 2 threads, specs/uav/paper_flight_test_windy.json, seed 1)
# environment: BUILD_DIR (default build), REPORT (default $BUILD_DIR/campaign.json),
#              FIGURE (default docs/figures/campaign_windy.png), DES_PYTHON (the interpreter
#              with matplotlib, as for des plot; default /usr/bin/python3), TMPDIR
set -euo pipefail
cd "$(dirname "$0")/.."

. scripts/bench_common.sh
cmake --build "$build" --target des_bench_campaign >/dev/null
report=${REPORT:-$build/campaign.json}
figure=${FIGURE:-docs/figures/campaign_windy.png}
python=${DES_PYTHON:-/usr/bin/python3}

# Exit 1 says that some flight failed: the report lists it, and is drawn as any other.
status=0
"$build/bin/des_bench_campaign" "$@" >"$work/campaign.json" || status=$?
[ "$status" -le 1 ] || exit "$status"
mv "$work/campaign.json" "$report"
mkdir -p "$(dirname "$figure")"
"$python" scripts/plot_campaign.py "$report" "$figure"
"$python" - "$report" "$figure" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
t, d = r["reach_time_s"], r["min_leader_distance_m"]
print(f"{r['scenario']}: {r['reached']} of {r['flights']} reached ({len(r['failures'])} failed);"
      f" reach time min {t['min']:.2f} median {t['median']:.2f} p90 {t['p90']:.2f}"
      f" p99 {t['p99']:.2f} max {t['max']:.2f} s (largest bound"
      f" {r['largest_reach_bound_s']:.2f} s); least leader distance min {d['min']:.2f}"
      f" median {d['median']:.2f} max {d['max']:.2f} m (safety radius"
      f" {r['safety_radius_m']:g} m); {r['seconds']:.2f} s on {r['threads']} threads,"
      f" {r['flights_per_second']:.0f} flights/s; report {sys.argv[1]}, figure {sys.argv[2]}")
PY
exit "$status"

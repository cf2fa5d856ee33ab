#!/usr/bin/env bash
# The main job: builds the des command only (target des_cli; the figures' script,
# python/plot_formation.py, runs from the source tree) and runs the paper's flight test
# end to end (certify the partition, abstract it, synthesise the supervisor, simulate the
# closed loop with and without smoothing, export JSON/DOT/CSV and draw the figures) into
# out/paper_flight_test/, then the small-factory synthesis into out/small_factory/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh des_cli
des=build/bin/des
$des run specs/uav/paper_flight_test.json --out out/paper_flight_test
echo "wrote out/paper_flight_test/ (summary.json, supervisor.json/.dot, run.csv, *.png)" >&2
mkdir -p out/small_factory
$des synth specs/des/small_factory/problem.json -o out/small_factory/supervisor.json \
     --dot out/small_factory/supervisor.dot --stats

#!/usr/bin/env bash
# The main job: builds the toolkit and synthesises the supervisor of Wonham's small
# factory, writing it as JSON and DOT (and a PNG when Graphviz is present) into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
mkdir -p out
des=build/bin/des
$des synth specs/des/small_factory/problem.json -o out/small_factory_supervisor.json \
     --dot out/small_factory_supervisor.dot --stats
$des info out/small_factory_supervisor.json
if command -v dot >/dev/null; then
  dot -Tpng out/small_factory_supervisor.dot -o out/small_factory_supervisor.png
  echo "wrote out/small_factory_supervisor.{json,dot,png}"
fi

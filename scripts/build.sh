#!/usr/bin/env bash
# Configures and builds into build/ (Release, Ninja, warnings as errors): the targets
# named as arguments (e.g. scripts/build.sh des_cli), or everything when none is named.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DDES_WERROR=ON >/dev/null
if (($# > 0)); then
  cmake --build build -j"$(nproc)" --target "$@"
else
  cmake --build build -j"$(nproc)"
fi

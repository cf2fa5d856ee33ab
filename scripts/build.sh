#!/usr/bin/env bash
# Configures and builds into build/ (Release, Ninja, warnings as errors).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DDES_WERROR=ON >/dev/null
cmake --build build -j"$(nproc)"

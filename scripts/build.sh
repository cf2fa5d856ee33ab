#!/usr/bin/env bash
# Configures and builds into build/ (Release, Ninja, warnings as errors): the targets
# named as arguments (e.g. scripts/build.sh des_cli), or everything when none is named.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
# The Python module and MPI are required here, not merely used when found, so that the
# tests never lose them silently; the module is built for Debian's python3, for which
# install-deps.sh installs NumPy and pybind11 (another python3 may come first on PATH).
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DDES_WERROR=ON \
      -DDES_BUILD_PYTHON=ON -DPython3_EXECUTABLE=/usr/bin/python3 -DDES_MPI=ON >/dev/null
if (($# > 0)); then
  cmake --build build -j"$(nproc)" --target "$@"
else
  cmake --build build -j"$(nproc)"
fi

#!/usr/bin/env bash
# Configures and builds build-sanitize/: one clang build under AddressSanitizer and
# UndefinedBehaviorSanitizer with libFuzzer's coverage, so that the test suite and the
# fuzz harnesses (docs/fuzzing.md) share one instrumented build of the libraries. Builds
# the targets named as arguments, or everything when none is named.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh fuzz
# Line tables are all a sanitizer's report needs, and cost far less to build than -g.
# Without MPI: Open MPI's start-up leaks under LeakSanitizer, so this build's des verify
# is one process (and the mpirun test is not registered); the in-process ranks of
# tests/abstraction/verify_processes_test.cpp still check the distribution here.
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
      -DDES_WERROR=ON -DDES_FUZZ=ON -DDES_BUILD_BENCH=OFF -DDES_MPI=OFF >/dev/null
if (($# > 0)); then
  cmake --build build-sanitize -j"${DES_JOBS:-$(nproc)}" --target "$@"
else
  cmake --build build-sanitize -j"${DES_JOBS:-$(nproc)}"
fi

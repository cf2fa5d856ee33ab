#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test twice: a Release build with
# warnings as errors (plus a user project built against the installed package), then a
# clang build under AddressSanitizer and UndefinedBehaviorSanitizer, whose fuzz harnesses
# then run for a bounded time.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
scripts/test_package.sh
scripts/sanitize.sh
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)"
# Every reader under libFuzzer for 30 s, from the same build.
scripts/fuzz.sh 30

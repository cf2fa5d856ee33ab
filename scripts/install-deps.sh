#!/usr/bin/env bash
# Installs the Debian packages the project builds, tests and plots with (as root; only
# what is missing, so a second run costs nothing). With the argument "fuzz", also the
# clang toolchain of the libFuzzer harnesses (docs/fuzzing.md), which the build and the
# demo do not need.
set -euo pipefail
packages=(g++ cmake ninja-build libeigen3-dev libboost-graph-dev nlohmann-json3-dev catch2
          libcli11-dev libbdd-dev python3 python3-matplotlib graphviz time
          pybind11-dev python3-dev python3-numpy python3-pytest python3-setuptools python3-pip
          python3-venv libopenmpi-dev openmpi-bin)
[ "${1:-}" != fuzz ] || packages+=(clang libclang-rt-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

#!/usr/bin/env bash
# Installs the Release build into a scratch prefix and builds tests/package against it
# with find_package(des), then checks the consumer's small-factory supervisor size.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/des-package.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
# Boost and the libraries' private folders are their own business: no private header is
# installed and Boost is not asked for.
if find "$scratch/prefix" -name product_explorer.h -o -name verify_codec.h | grep -q . ||
   grep -rqs Boost "$scratch/prefix"/lib*/cmake/des; then
  echo "package test: the installed package exposes a private header or depends on Boost" >&2
  exit 1
fi
cmake -S tests/package -B "$scratch/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/consumer" >/dev/null
got=$("$scratch/consumer/consumer" specs/des/small_factory/problem.json)
if [ "$got" != "12 25" ]; then
  echo "package test: expected '12 25' (states transitions), got '$got'" >&2
  exit 1
fi
echo "package test: find_package(des) consumer built and ran (small factory: $got)"
# The Python module, when the build has it, imports from the documented place under the
# prefix (docs/python.md), away from the build tree.
if compgen -G "$build/python/des*.so" >/dev/null; then
  version=$(/usr/bin/python3 -c 'import sys; print("%d.%d" % sys.version_info[:2])')
  site="$scratch/prefix/lib/python$version/site-packages"
  machine="$PWD/specs/des/small_factory/machine1.json"
  module=$(cd "$scratch" && PYTHONPATH="$site" /usr/bin/python3 -c \
    'import des, sys; print(des.__file__, des.read(sys.argv[1]).num_states)' "$machine")
  case "$module" in
    "$site"/des*.so" 3") echo "package test: the installed Python module imports ($module)" ;;
    *) echo "package test: expected the module under $site, got '$module'" >&2; exit 1 ;;
  esac
fi

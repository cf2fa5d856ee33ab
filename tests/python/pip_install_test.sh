#!/usr/bin/env bash
# pip install . into a fresh virtual environment, reusing the CMake build tree BUILD_DIR
# (DES_CMAKE_BUILD_DIR), then imports the installed module away from the source tree,
# synthesises the small factory's supervisor with it and uninstalls it.
set -euo pipefail
if [ $# -ne 4 ]; then
  echo "usage: $0 SOURCE_DIR BUILD_DIR PYTHON VERSION" >&2
  exit 2
fi
source_dir=$(cd "$1" && pwd)
build_dir=$(cd "$2" && pwd)
python=$3
version=$4
scratch=$(mktemp -d "${TMPDIR:-/tmp}/des-pip.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
fail() { echo "pip install test: $*" >&2; exit 1; }

# Nothing but the repository and Debian's packages: no pip configuration or index, no
# user site, and not the build tree's module that PYTHONPATH may name.
unset PYTHONPATH
for variable in $(compgen -e); do
  case $variable in PIP_*) unset "$variable" ;; esac
done
export PIP_CONFIG_FILE=/dev/null PYTHONNOUSERSITE=1

# NumPy through the system site-packages; the venv's pip and setuptools are Debian's
# wheels (python3-pip-whl, python3-setuptools-whl).
"$python" -m venv --system-site-packages "$scratch/venv"
venv_python=$scratch/venv/bin/python

listing=$(ls -A "$source_dir")
DES_CMAKE_BUILD_DIR=$build_dir "$venv_python" -m pip install --quiet \
  --no-build-isolation --no-deps --no-index --no-cache-dir "$source_dir"
# setuptools writes at the top of the tree when it writes there at all (build/,
# des.egg-info); setup.py keeps both in a scratch folder.
if [ "$(ls -A "$source_dir")" != "$listing" ]; then
  diff <(echo "$listing") <(ls -A "$source_dir") >&2 || true
  fail "pip install wrote into the source tree $source_dir"
fi

# From the scratch folder, so that nothing of the source tree is on sys.path.
cd "$scratch"
"$venv_python" - "$scratch/venv" "$source_dir" "$version" <<'EOF'
import importlib.metadata
import pathlib
import sys

import des

venv = pathlib.Path(sys.argv[1]).resolve()
source, version = pathlib.Path(sys.argv[2]), sys.argv[3]
module = pathlib.Path(des.__file__).resolve()
assert venv in module.parents, f"des was imported from {module}, outside {venv}"
installed = importlib.metadata.version("des")
assert installed == version, f"{installed} installed, CMakeLists.txt says {version}"
factory = source / "specs" / "des" / "small_factory"
machines = [des.read(factory / "machine1.json"), des.read(factory / "machine2.json")]
supervisor, stats = des.synth(machines, [des.read(factory / "buffer.json")])
assert (supervisor.num_states, supervisor.num_transitions) == (12, 25), supervisor
print(f"pip install test: des {installed} from {module} synthesises {supervisor}")
EOF

"$venv_python" -m pip uninstall --quiet -y des
"$venv_python" - "$scratch/venv" <<'EOF'
import importlib.util
import pathlib
import sys

venv = pathlib.Path(sys.argv[1]).resolve()
spec = importlib.util.find_spec("des")
assert spec is None or venv not in pathlib.Path(spec.origin).resolve().parents, \
    f"des is still importable from {spec.origin} after pip uninstall"
print("pip install test: pip uninstall -y des removed it")
EOF

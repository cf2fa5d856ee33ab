"""Builds the Python module des with CMake for pip install . (docs/python.md, "Installing
with pip"); the project's metadata is in pyproject.toml."""

import atexit
import os
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext
from setuptools.errors import ExecError, SetupError

SOURCE_DIR = Path(__file__).resolve().parent

# Only the module and the libraries it links: the tests, the des command and the
# benchmarks are not installed by pip. MPI off: a module for one interpreter process
# gains nothing from it, and would then need Open MPI's development files to build and
# its libraries to import.
CMAKE_OPTIONS = [
    "-DCMAKE_BUILD_TYPE=Release",
    "-DDES_BUILD_TESTS=OFF",
    "-DDES_BUILD_TOOLS=OFF",
    "-DDES_BUILD_BENCH=OFF",
    "-DDES_BUILD_PYTHON=ON",
    "-DDES_MPI=OFF",
]


def run(command):
    try:
        subprocess.run([str(word) for word in command], check=True)
    except FileNotFoundError:
        raise ExecError(f"{command[0]} not found (scripts/install-deps.sh installs "
                        "it)") from None
    except subprocess.CalledProcessError as error:
        raise ExecError(f"{' '.join(map(str, command))} failed with exit code "
                        f"{error.returncode}") from None


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    """Builds the target des_python and takes the module it writes to BUILD/python/."""

    def build_extension(self, ext):
        reuse = os.environ.get("DES_CMAKE_BUILD_DIR")
        if reuse:
            build_dir = Path(reuse).resolve()
            if not (build_dir / "CMakeCache.txt").is_file():
                raise SetupError(f"DES_CMAKE_BUILD_DIR={reuse} is not a configured CMake "
                                 "build tree (it has no CMakeCache.txt)")
        else:
            build_dir = Path(self.build_temp).resolve()
            generator = []
            # Ninja where there is one, as scripts/build.sh; CMAKE_GENERATOR chooses.
            if "CMAKE_GENERATOR" not in os.environ and shutil.which("ninja"):
                generator = ["-G", "Ninja"]
            run(["cmake", "-S", SOURCE_DIR, "-B", build_dir, *generator, *CMAKE_OPTIONS,
                 f"-DPython3_EXECUTABLE={sys.executable}"])
        # Ninja would otherwise run cores + 2 jobs; CMAKE_BUILD_PARALLEL_LEVEL chooses.
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        run(["cmake", "--build", build_dir, "--target", "des_python", "--parallel", jobs])

        # The name carries the interpreter's ABI, so a module built for another Python
        # (a reused tree configured for another interpreter) is not taken.
        built = build_dir / "python" / ("des" + sysconfig.get_config_var("EXT_SUFFIX"))
        if not built.is_file():
            found = sorted(p.name for p in (build_dir / "python").glob("des*.so"))
            raise SetupError(f"{built} was not built; {build_dir / 'python'} has "
                             f"{found or 'no module'} (a build for another Python? "
                             f"this one is {sys.executable})")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


# setuptools' own build folder and egg-info go to a scratch folder, not the checkout:
# its default build/ is the project's CMake build tree (scripts/build.sh). A
# --build-base given on the command line still wins.
scratch = tempfile.mkdtemp(prefix="des-setuptools-")
atexit.register(shutil.rmtree, scratch, ignore_errors=True)

setup(
    # The one extension module is all there is; without packages=[], setuptools would
    # take the top-level folders (bench, specs, ...) for packages.
    packages=[],
    ext_modules=[CMakeExtension("des")],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": scratch}, "egg_info": {"egg_base": scratch}},
)

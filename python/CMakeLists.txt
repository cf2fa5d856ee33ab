# The Python module `des` (docs/python.md): a thin pybind11 layer over libdes that
# converts types and calls the library. Built into ${PROJECT_BINARY_DIR}/python, which
# is what PYTHONPATH names to import it from the build tree.
#
# Not built in the sanitizer and fuzz builds: an extension module instrumented with
# AddressSanitizer cannot be loaded into the uninstrumented python interpreter without
# preloading the ASan runtime (LD_PRELOAD), which would make the sanitized test run
# depend on the runtime's path. Those builds test the libraries through Catch2 instead.
if(DES_SANITIZE OR DES_FUZZ)
  message(STATUS "Python module: not built (DES_SANITIZE or DES_FUZZ is on)")
  return()
endif()

# Development.Module: an extension module does not link libpython. An interpreter other
# than the one with NumPy (a pyenv shim first on PATH, say) is passed over by naming
# the right one: -DPython3_EXECUTABLE=/usr/bin/python3.
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
# Only once Python is found: pybind11 would otherwise search by itself, and fail hard.
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(des_python_default ON)
else()
  set(des_python_default OFF)
endif()
option(DES_BUILD_PYTHON "Build the Python module des (needs pybind11, Python 3 and NumPy)"
       ${des_python_default})
if(NOT DES_BUILD_PYTHON)
  message(STATUS "Python module: not built (pybind11, Python 3 development files or "
                 "NumPy not found; scripts/install-deps.sh installs them)")
  return()
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "DES_BUILD_PYTHON is on but pybind11, Python 3 development files or "
                      "NumPy are missing (scripts/install-deps.sh installs them)")
endif()
message(STATUS "Python module: built for ${Python3_EXECUTABLE} (${Python3_VERSION})")

# NO_EXTRAS: no link-time optimisation, which gains a thin layer nothing (libdes is not
# built for it) and costs a serial LTO pass at every link.
pybind11_add_module(des_python NO_EXTRAS des_module.cpp bindings.cpp automaton_bindings.cpp
                    operation_bindings.cpp formation_bindings.cpp)
set_target_properties(des_python PROPERTIES
  OUTPUT_NAME des
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
# pybind11's and Python's headers are not ours to keep free of warnings.
target_include_directories(des_python SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS}
                           ${Python3_INCLUDE_DIRS})
target_link_libraries(des_python PRIVATE des::des des::abstraction des_warnings)

if(DES_BUILD_TESTS AND TARGET des_cli)
  add_test(NAME python_bindings
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python_bindings PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;DES_BINARY=$<TARGET_FILE:des_cli>;DES_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
# pip install . (setup.py) into a fresh venv, reusing this build tree for the module
# (DES_CMAKE_BUILD_DIR) rather than compiling the libraries again.
if(DES_BUILD_TESTS)
  add_test(NAME python_pip_install
           COMMAND ${PROJECT_SOURCE_DIR}/tests/python/pip_install_test.sh
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${Python3_EXECUTABLE}
                   ${PROJECT_VERSION})
endif()

# Installed where Python looks for the modules of a prefix, lib/pythonX.Y/site-packages
# (Python's own layout, not CMAKE_INSTALL_LIBDIR, which may be multiarch): then
# PYTHONPATH=<prefix>/lib/pythonX.Y/site-packages imports it. libdes and libabstraction
# are linked in statically, so the module stands alone there.
set(DES_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where cmake --install puts the Python module des, relative to the prefix")
install(TARGETS des_python LIBRARY DESTINATION ${DES_PYTHON_INSTALL_DIR})

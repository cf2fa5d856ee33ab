cmake_minimum_required(VERSION 3.18)
project(des VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DES_WERROR "Treat compiler warnings as errors" OFF)
option(DES_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DES_BUILD_TESTS "Build the test suite" ON)
option(DES_BUILD_TOOLS "Build the des command" ON)
option(DES_BUILD_BENCH "Build the benchmark generators" ON)
option(DES_FUZZ "Build the fuzz harnesses for libFuzzer (clang; docs/fuzzing.md)" OFF)

add_library(des_warnings INTERFACE)
target_compile_options(des_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${DES_WERROR}>:-Werror>)
# The command's and the tests' own code parses arguments, prints and checks; their time
# is spent in the libraries. Release builds compile those thin layers at -O1, which
# halves their compile time and leaves the test time as it was (docs/benchmarks.md, "The
# test command"); the libraries keep -O3. Sanitizer builds keep their flags: there, -O1
# test code runs markedly slower.
function(des_thin_optimisation target)
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(${target} PRIVATE -O1)
  endif()
endfunction()

if(DES_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DES_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DES_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation everywhere; only the harnesses link libFuzzer's driver.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(nlohmann_json 3.10 REQUIRED)
find_package(Boost 1.71 REQUIRED)  # Boost.Graph is header-only
find_package(Threads REQUIRED)
# MPI spreads des verify over the processes mpirun starts (docs/install.md says why Open
# MPI). DES_MPI defaults to whether MPI is found; on, MPI is required (scripts/build.sh);
# off, it is not looked for and the process group is this one process.
if(NOT DEFINED DES_MPI OR DES_MPI)
  # MPI's C interface only: the C++ bindings' header is deprecated, and gone from MPI 3.
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX)
endif()
option(DES_MPI "Spread des verify over mpirun's processes (default: when MPI is found)"
       ${MPI_CXX_FOUND})
if(DES_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "DES_MPI is on but no MPI was found (scripts/install-deps.sh installs "
                      "Open MPI; -DDES_MPI=OFF builds without)")
endif()
if(DES_MPI)
  message(STATUS "MPI ${MPI_CXX_VERSION}: des verify spreads over the processes of "
                 "${MPIEXEC_EXECUTABLE}")
else()
  message(STATUS "MPI: not used (DES_MPI is off): des verify runs in one process")
endif()
# BuDDy, the BDD package of the symbolic engine (docs/symbolic.md says why this one).
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(BuDDy REQUIRED)

include(GNUInstallDirs)
add_subdirectory(libdes)
add_subdirectory(libabstraction)
if(DES_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(DES_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DES_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2.13 REQUIRED)
  add_subdirectory(tests)
endif()
if(DES_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(python)

# The CMake package that user projects consume with find_package(des).
include(CMakePackageConfigHelpers)
install(EXPORT desTargets NAMESPACE des:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/des)
configure_package_config_file(cmake/desConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/desConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/des)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/desConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/desConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/desConfigVersion.cmake
              cmake/FindBuDDy.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/des)

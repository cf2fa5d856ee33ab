include(Catch)
add_library(des_catch_main OBJECT catch_main.cpp)
target_link_libraries(des_catch_main PUBLIC Catch2::Catch2)

# One executable per directory, with one precompiled header, keeps the builds short: the
# test framework and the JSON library are parsed once, and each directory is linked once.
# Each test file stays its own ctest test (named DIR_STEM), selected by the tag Catch2
# gives its file; a selection that matches no test case fails rather than passing empty.
function(des_add_test_executable target)
  add_executable(${target} $<TARGET_OBJECTS:des_catch_main>)
  target_link_libraries(${target} PRIVATE ${ARGN} Catch2::Catch2 des_warnings)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    DES_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DES_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_precompile_headers(${target} PRIVATE <catch2/catch.hpp> <nlohmann/json.hpp>
    <string> <vector> <map> <memory> <functional> <algorithm>)
  des_thin_optimisation(${target})
endfunction()

function(des_add_test_file target prefix source)
  target_sources(${target} PRIVATE ${source})
  get_filename_component(stem ${source} NAME_WE)
  add_test(NAME ${prefix}_${stem}
           COMMAND ${target} --filenames-as-tags --warn NoTests "[#${stem}]")
endfunction()

# The longest tests (docs/benchmarks.md, "The test command") start first, so that they do
# not run alone at the end.
function(des_long_tests)
  set_tests_properties(${ARGN} PROPERTIES COST 1000)
endfunction()

# The executable ${dir}_tests of a directory's *_test.cpp.
function(des_add_test_dir dir)
  des_add_test_executable(${dir}_tests ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  foreach(source ${sources})
    des_add_test_file(${dir}_tests ${dir} ${source})
  endforeach()
endfunction()

des_add_test_dir(des des::des)
des_add_test_dir(abstraction des::abstraction)

# Tests of the des command run the built binary, so they are built after it.
if(TARGET des_cli)
  find_package(CLI11 2.1 REQUIRED)
  des_add_test_dir(cli des::des des::abstraction nlohmann_json::nlohmann_json CLI11::CLI11)
  target_compile_definitions(cli_tests PRIVATE DES_COMMAND="$<TARGET_FILE:des_cli>")
  add_dependencies(cli_tests des_cli)
  # guarded is tested in process, compiled from the command's own source; a campaign's
  # flights are flown in process, then again by the command.
  target_sources(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/des/command.cpp)
  target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/des)
  # The C that des codegen writes is compiled and run with the system's compiler; when
  # none is found the test fails, rather than passing with nothing checked.
  find_program(DES_C_COMPILER NAMES cc gcc clang)
  target_compile_definitions(cli_tests PRIVATE DES_C_COMPILER="${DES_C_COMPILER}")
  # The command's tests are the slowest to compile (each instantiates the JSON library's
  # and the framework's templates anew): two unity batches, one per core.
  set_target_properties(cli_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 10)
  # des verify under mpirun against one process, where the build has MPI and a launcher.
  # Open MPI's mpirun must be told that two processes may share fewer cores, and that
  # root (a CI container) may run them.
  if(DES_MPI AND MPIEXEC_EXECUTABLE)
    execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE des_mpiexec_version
                    ERROR_QUIET)
    if(des_mpiexec_version MATCHES "Open MPI|OpenRTE")
      set(des_mpiexec_flags "--oversubscribe --allow-run-as-root")
    endif()
    des_add_test_executable(cli_mpi_tests nlohmann_json::nlohmann_json)
    des_add_test_file(cli_mpi_tests cli ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi/verify_mpi_test.cpp)
    target_compile_definitions(cli_mpi_tests PRIVATE DES_COMMAND="$<TARGET_FILE:des_cli>"
      DES_MPIEXEC="${MPIEXEC_EXECUTABLE}" DES_MPIEXEC_NUMPROC_FLAG="${MPIEXEC_NUMPROC_FLAG}"
      DES_MPIEXEC_FLAGS="${des_mpiexec_flags} ${MPIEXEC_PREFLAGS}")
    add_dependencies(cli_mpi_tests des_cli)
    des_long_tests(cli_verify_mpi_test)
    if(TARGET des_bench_campaign)
      target_compile_definitions(cli_mpi_tests PRIVATE
        DES_BENCH_CAMPAIGN="$<TARGET_FILE:des_bench_campaign>")
      add_dependencies(cli_mpi_tests des_bench_campaign)
    endif()
  endif()
endif()

# White-box tests reach private headers: libdes's product explorer, id index, platform
# module and symbolic engine; libabstraction's byte form of counterexamples. The symbolic
# engine, its attractor and the reduction are tested on the benchmark families of
# bench/families.h. The process group's test knows whether the build joins MPI worlds.
target_include_directories(des_tests PRIVATE ${PROJECT_SOURCE_DIR}/libdes/src
                           ${PROJECT_SOURCE_DIR}/bench)
target_compile_definitions(des_tests PRIVATE DES_MPI_BUILT=$<BOOL:${DES_MPI}>)
target_include_directories(abstraction_tests PRIVATE ${PROJECT_SOURCE_DIR}/libabstraction/src)

des_long_tests(abstraction_verifier_test abstraction_verify_processes_test)
if(TARGET des_cli)
  des_long_tests(cli_team_test cli_verify_test)
endif()

# Without DES_FUZZ, the fuzz harnesses replay their seeds and past findings as tests.
if(NOT DES_FUZZ)
  add_subdirectory(fuzz)
endif()

# The include structure of docs/architecture.md: roots, des/support's independence, no
# private folder read across libraries, no include cycle.
find_program(DES_PYTHON3 NAMES python3 REQUIRED)
add_test(NAME layout COMMAND ${DES_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_layout.py
                             ${PROJECT_SOURCE_DIR})

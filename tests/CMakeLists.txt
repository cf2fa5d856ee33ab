include(Catch)
add_library(des_catch_main OBJECT catch_main.cpp)
target_link_libraries(des_catch_main PUBLIC Catch2::Catch2)

# One executable per test file keeps rebuilds small and failures easy to place.
function(des_add_test target source)
  add_executable(${target} ${source} $<TARGET_OBJECTS:des_catch_main>)
  target_link_libraries(${target} PRIVATE ${ARGN} Catch2::Catch2 des_warnings)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    DES_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DES_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME ${target} COMMAND ${target})
endfunction()

# The tests of a directory's *_test.cpp, listed in ${dir}_TEST_TARGETS.
function(des_add_test_dir dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  set(targets)
  foreach(source ${sources})
    get_filename_component(stem ${source} NAME_WE)
    set(target ${dir}_${stem})
    des_add_test(${target} ${source} ${ARGN})
    list(APPEND targets ${target})
  endforeach()
  set(${dir}_TEST_TARGETS ${targets} PARENT_SCOPE)
endfunction()

des_add_test_dir(des des::des)
des_add_test_dir(abstraction des::abstraction)

# Tests of the des command run the built binary, so they are built after it.
if(TARGET des_cli)
  des_add_test_dir(cli nlohmann_json::nlohmann_json)
  foreach(target ${cli_TEST_TARGETS})
    target_compile_definitions(${target} PRIVATE DES_COMMAND="$<TARGET_FILE:des_cli>")
    add_dependencies(${target} des_cli)
  endforeach()
  # guarded is tested in process, compiled from the command's own source.
  find_package(CLI11 2.1 REQUIRED)
  target_sources(cli_guarded_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/des/command.cpp)
  target_include_directories(cli_guarded_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/des)
  target_link_libraries(cli_guarded_test PRIVATE des::des CLI11::CLI11)
  # The C that des codegen writes is compiled and run with the system's compiler; when
  # none is found the test fails, rather than passing with nothing checked.
  find_program(DES_C_COMPILER NAMES cc gcc clang)
  target_compile_definitions(cli_codegen_test PRIVATE DES_C_COMPILER="${DES_C_COMPILER}")
  target_link_libraries(cli_codegen_test PRIVATE des::des des::abstraction)
  target_compile_definitions(cli_formation_codegen_test PRIVATE DES_C_COMPILER="${DES_C_COMPILER}")
  target_link_libraries(cli_formation_codegen_test PRIVATE des::abstraction)
  # A campaign's flights are flown in process, then again by the command.
  target_link_libraries(cli_campaign_test PRIVATE des::abstraction)
  # des verify under mpirun against one process, where the build has MPI and a launcher.
  # Open MPI's mpirun must be told that two processes may share fewer cores, and that
  # root (a CI container) may run them.
  if(DES_MPI AND MPIEXEC_EXECUTABLE)
    execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE des_mpiexec_version
                    ERROR_QUIET)
    if(des_mpiexec_version MATCHES "Open MPI|OpenRTE")
      set(des_mpiexec_flags "--oversubscribe --allow-run-as-root")
    endif()
    des_add_test(cli_verify_mpi_test cli/mpi/verify_mpi_test.cpp nlohmann_json::nlohmann_json)
    target_compile_definitions(cli_verify_mpi_test PRIVATE DES_COMMAND="$<TARGET_FILE:des_cli>"
      DES_MPIEXEC="${MPIEXEC_EXECUTABLE}" DES_MPIEXEC_NUMPROC_FLAG="${MPIEXEC_NUMPROC_FLAG}"
      DES_MPIEXEC_FLAGS="${des_mpiexec_flags} ${MPIEXEC_PREFLAGS}")
    add_dependencies(cli_verify_mpi_test des_cli)
    if(TARGET des_bench_campaign)
      target_compile_definitions(cli_verify_mpi_test PRIVATE
        DES_BENCH_CAMPAIGN="$<TARGET_FILE:des_bench_campaign>")
      add_dependencies(cli_verify_mpi_test des_bench_campaign)
    endif()
  endif()
endif()

# White-box tests of private parts of libdes: the product explorer, the id index, the
# platform module (background paging, the tuning switch, failures of the atomic writer),
# the symbolic engine's exact counts.
foreach(target des_product_explorer_test des_fault_ahead_test des_id_index_test
               des_atomic_write_test des_platform_tuning_test des_symbolic_supcon_test)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/libdes/src)
endforeach()

# The verifier's byte form of counterexamples is private to libabstraction.
target_include_directories(abstraction_verify_processes_test PRIVATE
  ${PROJECT_SOURCE_DIR}/libabstraction/src)

# The process group's test knows whether the build joins MPI worlds.
target_compile_definitions(des_process_group_test PRIVATE DES_MPI_BUILT=$<BOOL:${DES_MPI}>)

# The symbolic engine, its attractor and the reduction are tested on the benchmark
# families, built by bench/families.h.
foreach(target des_symbolic_supcon_test des_supervisor_reduction_test des_symbolic_attractor_test)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/bench)
endforeach()

# Without DES_FUZZ, the fuzz harnesses replay their seeds and past findings as tests.
if(NOT DES_FUZZ)
  add_subdirectory(fuzz)
endif()

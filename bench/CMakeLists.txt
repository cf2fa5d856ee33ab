# Generators of scalable synthesis problems for scripts/bench_synth.sh; not installed.
add_executable(des_bench_generate generate_families.cpp)
set_target_properties(des_bench_generate PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(des_bench_generate PRIVATE des::des des_warnings)

# The closed-loop simulation of a formation scenario and the actuator's control().
add_executable(des_bench_simulation bench_simulation.cpp)
set_target_properties(des_bench_simulation PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_definitions(des_bench_simulation PRIVATE DES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(des_bench_simulation PRIVATE des::abstraction des_warnings)

# Certification of explicit tables on 10^6 regions and one actuator-like evaluation.
add_executable(des_bench_abstraction bench_abstraction.cpp)
set_target_properties(des_bench_abstraction PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(des_bench_abstraction PRIVATE des::abstraction des_warnings)

# The region-level sampled check of the paper's partition, 1000 trajectories per region
# and label.
add_executable(des_bench_verify bench_verify.cpp)
set_target_properties(des_bench_verify PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_definitions(des_bench_verify PRIVATE DES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(des_bench_verify PRIVATE des::abstraction des_warnings)

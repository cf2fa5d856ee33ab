# Benchmark programs, built into bin/ next to des; not installed. Each knows the source
# tree, for the scenarios in specs/.
function(des_add_bench target source library)
  add_executable(${target} ${source})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_compile_definitions(${target} PRIVATE DES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${target} PRIVATE ${library} des_warnings)
endfunction()

# Generators of scalable synthesis problems for scripts/bench_synth.sh.
des_add_bench(des_bench_generate generate_families.cpp des::des)

# The closed-loop simulation of a formation scenario and the actuator's control().
des_add_bench(des_bench_simulation bench_simulation.cpp des::abstraction)

# Certification of explicit tables on 10^6 regions and one actuator-like evaluation.
des_add_bench(des_bench_abstraction bench_abstraction.cpp des::abstraction)

# The region-level sampled check of the paper's partition, 1000 trajectories per region
# and label.
des_add_bench(des_bench_verify bench_verify.cpp des::abstraction)

# The Monte-Carlo flight campaign of the windy flight test: 1000 flights from keyed
# admissible starts, each in its own gusts and noise, on 2 threads.
des_add_bench(des_bench_campaign bench_campaign.cpp des::abstraction)

# Attractor ranks of the families' supervisors and products, explicit and symbolic.
des_add_bench(des_bench_attractor bench_attractor.cpp des::des)

# Writing a supervisor of transfer-line 9 3's size atomically: format, write, fsync.
des_add_bench(des_bench_write bench_write.cpp des::des)

# The generated C of a 10^5-state supervisor, compiled with the system's C compiler:
# ns per step() and is_enabled(). Left out where there is no C compiler.
find_program(DES_C_COMPILER NAMES cc gcc clang)
if(DES_C_COMPILER)
  des_add_bench(des_bench_codegen bench_codegen.cpp des::des)
  target_compile_definitions(des_bench_codegen PRIVATE DES_C_COMPILER="${DES_C_COMPILER}")
endif()
# The on-board controller of des codegen --formation for the paper's flight test: ns per
# formation_step call, mean and worst over walks through every region.
if(DES_C_COMPILER)
  des_add_bench(des_bench_formation_codegen bench_formation_codegen.cpp des::abstraction)
  target_compile_definitions(des_bench_formation_codegen PRIVATE DES_C_COMPILER="${DES_C_COMPILER}")
endif()

# A team of followers on the prioritised route: plans for N = 2..6, a flight and the
# team's sampled flights of team_four_diamond.
des_add_bench(des_bench_team bench_team.cpp des::abstraction)

# The diagnosability verifier on sparse automata of 10^4, 3 10^4 and 10^5 states.
des_add_bench(des_bench_diagnosability bench_diagnosability.cpp des::des)
# The natural observer test and check on 10^4 to 10^5 states, an observer and not.
des_add_bench(des_bench_observer bench_observer.cpp des::des)

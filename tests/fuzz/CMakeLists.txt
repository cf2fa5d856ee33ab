# The fuzz harnesses (docs/fuzzing.md). With DES_FUZZ, libFuzzer binaries; otherwise each
# harness is linked with a plain main and run by ctest on its seeds and past findings,
# so that every finding's input is checked again in every build.
set(DES_FUZZ_HARNESSES automaton_json gen_format tct_ads umdes_fsm synthesis_problem scenario)
foreach(name ${DES_FUZZ_HARNESSES})
  set(target fuzz_${name})
  if(DES_FUZZ)
    add_executable(${target} ${name}_fuzz.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${name}_fuzz.cpp replay_main.cpp)
    set(folders ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND folders ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME ${target} COMMAND ${target} ${folders})
  endif()
  target_link_libraries(${target} PRIVATE des::abstraction nlohmann_json::nlohmann_json
                        des_warnings)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                             ${PROJECT_SOURCE_DIR}/tests/des)
endforeach()

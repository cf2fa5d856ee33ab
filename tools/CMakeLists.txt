find_package(CLI11 2.1 REQUIRED)
file(GLOB DES_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/des/*.cpp)
add_executable(des_cli ${DES_TOOL_SOURCES})
set_target_properties(des_cli PROPERTIES OUTPUT_NAME des RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(des_cli PRIVATE des::des des::abstraction CLI11::CLI11 des_warnings)
# Every subcommand includes CLI11 and the JSON library, both header-only: one precompiled
# header parses them once, and two unity batches (one per core) generate their inline
# code twice rather than once per subcommand.
target_precompile_headers(des_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)
des_thin_optimisation(des_cli)
set_target_properties(des_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 11)
# des run looks for its plotting script in the source tree, then where it is installed.
target_compile_definitions(des_cli PRIVATE
  DES_SOURCE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/python/plot_formation.py"
  DES_INSTALLED_PLOT_SCRIPT="${CMAKE_INSTALL_FULL_DATADIR}/des/plot_formation.py")
install(TARGETS des_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/python/plot_formation.py DESTINATION ${CMAKE_INSTALL_DATADIR}/des)

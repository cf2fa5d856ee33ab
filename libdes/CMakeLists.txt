# Two libraries. des_support (des/support/): what libdes and libabstraction share that is
# not about automata: errors, the JSON input layer, atomic writes and output directories,
# the id index, the parallel loop, process groups and their byte codec, splitmix64 and the
# platform module.
# des: automata and everything built on them, one folder per concept (docs/architecture.md).
file(GLOB DES_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/support/*.cpp)
add_library(des_support ${DES_SUPPORT_SOURCES})
add_library(des::support ALIAS des_support)
target_include_directories(des_support PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(des_support PUBLIC nlohmann_json::nlohmann_json Threads::Threads
                                  PRIVATE $<BUILD_INTERFACE:des_warnings>)
if(DES_MPI)
  # Only the process group calls MPI. Private, but a static library's consumers link it
  # all the same, so desConfig.cmake looks for MPI too.
  set_property(SOURCE src/support/process_group.cpp APPEND PROPERTY COMPILE_DEFINITIONS DES_HAVE_MPI)
  target_link_libraries(des_support PRIVATE MPI::MPI_CXX)
endif()

file(GLOB DES_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/core/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/operations/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/synthesis/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/symbolic/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/checks/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/codegen/*.cpp)
add_library(des ${DES_SOURCES})
add_library(des::des ALIAS des)
target_include_directories(des PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The private headers (src/FOLDER/*.h, included as "FOLDER/name.h"), never installed.
target_include_directories(des PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Boost.Graph is header-only and used only inside the library, so the installed package
# neither links nor looks for it.
target_link_libraries(des PUBLIC des::support
                          PRIVATE BuDDy::bdd $<BUILD_INTERFACE:Boost::boost> $<BUILD_INTERFACE:des_warnings>)
set_target_properties(des des_support PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS des_support des EXPORT desTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/des DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

file(GLOB DES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/src/platform/*.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/src/symbolic/*.cpp)
add_library(des ${DES_SOURCES})
add_library(des::des ALIAS des)
target_include_directories(des PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The private headers (src/, with the platform module in src/platform/), never installed.
target_include_directories(des PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Boost.Graph is header-only and used only inside the library, so the installed package
# neither links nor looks for it.
target_link_libraries(des PUBLIC nlohmann_json::nlohmann_json Threads::Threads
                          PRIVATE BuDDy::bdd $<BUILD_INTERFACE:Boost::boost> $<BUILD_INTERFACE:des_warnings>)
if(DES_MPI)
  # Only the process group calls MPI. Private, but a static library's consumers link it
  # all the same, so desConfig.cmake looks for MPI too.
  set_property(SOURCE src/process_group.cpp APPEND PROPERTY COMPILE_DEFINITIONS DES_HAVE_MPI)
  target_link_libraries(des PRIVATE MPI::MPI_CXX)
endif()
set_target_properties(des PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS des EXPORT desTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/des DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The continuous side: polar partition, vertex controls and their certification, the
# abstraction into libdes automata, the interface layer and the closed-loop simulation.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
file(GLOB ABSTRACTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp)
add_library(abstraction ${ABSTRACTION_SOURCES})
add_library(des::abstraction ALIAS abstraction)
target_include_directories(abstraction PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The private headers (src/FOLDER/*.h, included as "FOLDER/name.h"), never installed.
target_include_directories(abstraction PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(abstraction PUBLIC des::des Eigen3::Eigen
                                  PRIVATE $<BUILD_INTERFACE:des_warnings>)
set_target_properties(abstraction PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS abstraction EXPORT desTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/abstraction DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

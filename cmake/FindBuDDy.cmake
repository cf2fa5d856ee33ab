# Finds BuDDy, the BDD package of the symbolic engine (Debian libbdd-dev: bdd.h and a
# static libbdd.a). Defines BuDDy_FOUND and the imported target BuDDy::bdd.
find_path(BuDDy_INCLUDE_DIR bdd.h)
find_library(BuDDy_LIBRARY NAMES bdd)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(BuDDy REQUIRED_VARS BuDDy_LIBRARY BuDDy_INCLUDE_DIR)
if(BuDDy_FOUND AND NOT TARGET BuDDy::bdd)
  add_library(BuDDy::bdd UNKNOWN IMPORTED)
  set_target_properties(BuDDy::bdd PROPERTIES
    IMPORTED_LOCATION "${BuDDy_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${BuDDy_INCLUDE_DIR}")
endif()
mark_as_advanced(BuDDy_INCLUDE_DIR BuDDy_LIBRARY)

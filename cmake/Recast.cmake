# Debian's librecast-dev ships headers and shared libraries but no CMake config.
find_path(RECAST_INCLUDE_DIR Recast.h PATH_SUFFIXES recastnavigation REQUIRED)
find_library(RECAST_LIBRARY Recast REQUIRED)
find_library(DETOUR_LIBRARY Detour REQUIRED)
add_library(recast::recast INTERFACE IMPORTED)
set_target_properties(recast::recast PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES ${RECAST_INCLUDE_DIR}
  INTERFACE_LINK_LIBRARIES "${RECAST_LIBRARY};${DETOUR_LIBRARY}")

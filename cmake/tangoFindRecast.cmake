# recast::recast (Recast + Detour). Debian's librecast-dev ships headers and shared libraries
# but no CMake config. Used by the build and by the installed tangoConfig.cmake (tango::sim);
# leaves recast::recast undefined when the library is missing, so each caller reports it.
find_path(RECAST_INCLUDE_DIR Recast.h PATH_SUFFIXES recastnavigation)
find_library(RECAST_LIBRARY Recast)
find_library(DETOUR_LIBRARY Detour)
if(RECAST_INCLUDE_DIR AND RECAST_LIBRARY AND DETOUR_LIBRARY AND NOT TARGET recast::recast)
  add_library(recast::recast INTERFACE IMPORTED)
  set_target_properties(recast::recast PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES ${RECAST_INCLUDE_DIR}
    INTERFACE_LINK_LIBRARIES "${RECAST_LIBRARY};${DETOUR_LIBRARY}")
endif()

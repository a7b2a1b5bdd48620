# `cmake --install`: the stage libraries with their headers (include/tango/<stage>/), one
# CMake export per stage plus tangoConfig.cmake / tangoConfigVersion.cmake (lib/cmake/tango),
# tango.pc (lib/pkgconfig), the CLI (bin/) and the Python package (python/CMakeLists.txt).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(TANGO_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tango)

# Called by tango_add_stage: lib/libtango_<stage>.a, its headers and tango-<stage>-targets.cmake.
function(tango_install_stage name)
  install(TARGETS tango_${name} EXPORT tango-${name}-targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel)
  install(EXPORT tango-${name}-targets NAMESPACE tango::
    DESTINATION ${TANGO_CMAKE_INSTALL_DIR} COMPONENT devel)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/${name}/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tango/${name} COMPONENT devel
    FILES_MATCHING PATTERN "*.hpp" PATTERN "*_impl.hpp" EXCLUDE)  # _impl: private to the stage
endfunction()

# The pkg-config module of an outside package (tango.pc's Requires); empty for recast,
# which has none (its libraries go in Libs).
function(tango_pkgconfig_module_of package out)
  set(modules OpenCV=opencv4 Eigen3=eigen3 TBB=tbb ZLIB=zlib)
  set(module ${package})
  foreach(pair ${modules})
    string(REPLACE "=" ";" pair ${pair})
    list(GET pair 0 from)
    if(from STREQUAL package)
      list(GET pair 1 module)
    endif()
  endforeach()
  if(package STREQUAL "recast")
    set(module "")
  endif()
  set(${out} ${module} PARENT_SCOPE)
endfunction()

# After every stage: the package files, from what the stages recorded (cmake/TangoStage.cmake).
function(tango_install_package)
  get_property(stages GLOBAL PROPERTY TANGO_STAGES)
  set(TANGO_STAGE_TABLE "set(_tango_stages ${stages})\n")
  set(all_packages)
  set(libs)
  foreach(stage ${stages})
    get_property(deps GLOBAL PROPERTY TANGO_STAGE_DEPS_${stage})
    get_property(packages GLOBAL PROPERTY TANGO_STAGE_PACKAGES_${stage})
    string(APPEND TANGO_STAGE_TABLE "set(_tango_deps_${stage} ${deps})\nset(_tango_packages_${stage} ${packages})\n")
    list(APPEND all_packages ${packages})
    list(PREPEND libs -ltango_${stage})  # dependents before their dependencies
  endforeach()
  list(REMOVE_DUPLICATES all_packages)

  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tangoConfig.cmake.in
    ${PROJECT_BINARY_DIR}/tangoConfig.cmake INSTALL_DESTINATION ${TANGO_CMAKE_INSTALL_DIR})
  # 0.x: a minor release may break the interface.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/tangoConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/tangoConfig.cmake ${PROJECT_BINARY_DIR}/tangoConfigVersion.cmake
    ${PROJECT_SOURCE_DIR}/cmake/tangoFindRecast.cmake
    DESTINATION ${TANGO_CMAKE_INSTALL_DIR} COMPONENT devel)

  # pkg-config: the libraries are static, so everything they link is in Requires/Libs.
  set(requires)
  foreach(package ${all_packages})
    tango_pkgconfig_module_of(${package} module)
    if(module)
      list(APPEND requires ${module})
    elseif(package STREQUAL "recast")
      list(APPEND libs -lDetour -lRecast)
    endif()
  endforeach()
  list(APPEND libs ${TANGO_INSTRUMENT_LINK_FLAGS})
  list(JOIN requires " " TANGO_PC_REQUIRES)
  list(JOIN libs " " TANGO_PC_LIBS)
  file(RELATIVE_PATH TANGO_PC_PREFIX_FROM_PCFILEDIR ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig
       ${CMAKE_INSTALL_PREFIX})
  string(REGEX REPLACE "/$" "" TANGO_PC_PREFIX_FROM_PCFILEDIR ${TANGO_PC_PREFIX_FROM_PCFILEDIR})
  configure_file(${PROJECT_SOURCE_DIR}/cmake/tango.pc.in ${PROJECT_BINARY_DIR}/tango.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/tango.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT devel)
endfunction()

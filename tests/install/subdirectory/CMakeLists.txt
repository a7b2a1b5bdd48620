# A parent project that builds tango from source with add_subdirectory(): it keeps its own
# (empty) build type and needs none of tango's test, benchmark or Python packages.
# Configured (not built) by tests/install/run.sh; TANGO_SOURCE_DIR is the tango checkout.
cmake_minimum_required(VERSION 3.22)
project(tango_parent LANGUAGES CXX)
add_subdirectory(${TANGO_SOURCE_DIR} tango)
if(NOT TARGET tango::control)
  message(FATAL_ERROR "add_subdirectory(tango) defined no tango::control")
endif()
foreach(option TANGO_BUILD_TESTS TANGO_BUILD_BENCH TANGO_BUILD_PYTHON TANGO_INSTALL)
  if(${option})
    message(FATAL_ERROR "${option} is on in a parent project")
  endif()
endforeach()
get_property(build_type CACHE CMAKE_BUILD_TYPE PROPERTY VALUE)
if(NOT build_type STREQUAL "")
  message(FATAL_ERROR "add_subdirectory(tango) set the parent's CMAKE_BUILD_TYPE to '${build_type}'")
endif()

# One static library per stage folder (src/<stage>/**.cpp), so adding a source file
# never means editing a list. Public headers are included as "<stage>/<file>.hpp"; installed
# they are include/tango/<stage>/<file>.hpp (cmake/TangoInstall.cmake).
#
# Each stage records the stages and the outside packages it links (global properties
# TANGO_STAGES, TANGO_STAGE_DEPS_<stage>, TANGO_STAGE_PACKAGES_<stage>), so the installed
# tangoConfig.cmake finds, per requested component, exactly what that stage needs.
function(tango_add_stage name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  set(target tango_${name})
  if(NOT sources)  # a stage that has only headers so far
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
    target_link_libraries(${target} INTERFACE ${ARG_DEPS})
  else()
    add_library(${target} STATIC ${sources})
    set(scope PUBLIC)
    target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  # include/tango for the stages' own "core/..." includes, include for <tango/core/...>.
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tango> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} ${scope} cxx_std_20)
  foreach(flag ${TANGO_INSTRUMENT_LINK_FLAGS})  # sanitizer builds: their runtime, for installed users
    string(REPLACE "," "$<COMMA>" flag "${flag}")
    target_link_options(${target} INTERFACE $<INSTALL_INTERFACE:${flag}>)
  endforeach()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(tango::${name} ALIAS ${target})

  set(stages)
  set(packages)
  foreach(dep ${ARG_DEPS} ${ARG_PRIVATE_DEPS})
    if(dep MATCHES "^tango::(.+)$")
      list(APPEND stages ${CMAKE_MATCH_1})
    else()
      tango_package_of(${dep} package)
      list(APPEND packages ${package})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES packages)
  set_property(GLOBAL APPEND PROPERTY TANGO_STAGES ${name})
  set_property(GLOBAL PROPERTY TANGO_STAGE_DEPS_${name} ${stages})
  set_property(GLOBAL PROPERTY TANGO_STAGE_PACKAGES_${name} ${packages})
  if(TANGO_INSTALL)
    tango_install_stage(${name})
  endif()
endfunction()

# The package that defines link target `dep`, as tangoConfig.cmake finds it again:
# opencv_core -> OpenCV, Eigen3::Eigen -> Eigen3, PkgConfig::LIBZIP -> libzip, yaml-cpp -> yaml-cpp.
function(tango_package_of dep out)
  if(dep MATCHES "^opencv_")
    set(${out} OpenCV PARENT_SCOPE)
  elseif(dep STREQUAL "PkgConfig::LIBZIP")
    set(${out} libzip PARENT_SCOPE)
  elseif(dep MATCHES "^([^:]+)::")
    set(${out} ${CMAKE_MATCH_1} PARENT_SCOPE)
  else()
    set(${out} ${dep} PARENT_SCOPE)
  endif()
endfunction()

# One GoogleTest executable per stage folder (tests/<stage>/*_test.cpp), less the EXCLUDE'd
# file names.
function(tango_add_test_suite stage)
  cmake_parse_arguments(ARG "" "" "DEPS;EXCLUDE" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*_test.cpp)
  foreach(name ${ARG_EXCLUDE})
    list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/${name})
  endforeach()
  if(NOT sources)
    return()
  endif()
  add_executable(${stage}_tests ${sources} ${PROJECT_SOURCE_DIR}/tests/test_util.cpp)
  target_include_directories(${stage}_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${stage}_tests PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  # Paths are compiled in (test_util.hpp; the build folder in test_util.cpp), so tests find them however they are started.
  target_compile_definitions(${stage}_tests PRIVATE TANGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    TANGO_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # Labelled by stage, so a run can pick whole suites (`ctest -L core`, make check-sanitize).
  gtest_discover_tests(${stage}_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${stage})
endfunction()

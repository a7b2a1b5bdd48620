cmake_minimum_required(VERSION 3.22)
project(tango VERSION 0.1.0 LANGUAGES CXX)

# Settings for tango's own build only: a parent project that add_subdirectory()s tango keeps
# its build type, warnings and test/bench/Python choices (the stage targets carry C++20).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

option(TANGO_BUILD_TESTS "Build GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(TANGO_BUILD_BENCH "Build Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(TANGO_BUILD_PYTHON "Build the pybind11 module" ${PROJECT_IS_TOP_LEVEL})
option(TANGO_INSTALL "Install rules: libraries, headers, CMake package, pkg-config, CLI, Python"
       ${PROJECT_IS_TOP_LEVEL})

set(TANGO_OPENCV_COMPONENTS core imgproc imgcodecs features2d ximgproc dnn videoio calib3d)
find_package(OpenCV 4 REQUIRED COMPONENTS ${TANGO_OPENCV_COMPONENTS})
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(TBB REQUIRED)
find_package(assimp REQUIRED)
# Reference episode archives. pkg-config: Debian's libzip CMake config also wants the
# zipcmp/zipmerge tools (another package).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(ZLIB REQUIRED)    # habitat-lab .json.gz episode files
find_package(Threads REQUIRED)
include(cmake/tangoFindRecast.cmake)
if(NOT TARGET recast::recast)
  message(FATAL_ERROR "Recast/Detour not found (Debian: librecast-dev)")
endif()

if(PROJECT_IS_TOP_LEVEL)
  # -Wno-restrict: GCC 12 false positive on std::string concatenation (GCC PR 105329).
  add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-restrict)
endif()

include(cmake/TangoInstall.cmake)
include(cmake/TangoStage.cmake)
include(cmake/TangoVersion.cmake)
add_subdirectory(src)
add_subdirectory(apps/tango)
if(TANGO_INSTALL)
  tango_install_package()
endif()

if(TANGO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(TANGO_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(TANGO_BUILD_PYTHON AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()

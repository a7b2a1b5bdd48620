# The pybind11 module `tango._tango` plus the pure-Python package around it. The build
# tree is importable: PYTHONPATH=<build>/python python3 -c "import tango".
#
# The interpreter: by default the Debian one (numpy, pytest and pybind11 are Debian packages),
# never a pyenv/virtualenv python3 that happens to be first on PATH. Another one:
#   cmake -S . -B build-py312 -DTANGO_PYTHON_EXECUTABLE=/path/to/python3.12
# (-DPython3_EXECUTABLE=... on the first configure does the same); it needs its headers
# (Debian: python3.X-dev) and, to run, numpy.
if(DEFINED Python3_EXECUTABLE)
  set(default_python ${Python3_EXECUTABLE})
else()
  set(default_python /usr/bin/python3)
endif()
set(TANGO_PYTHON_EXECUTABLE ${default_python} CACHE FILEPATH "Python interpreter the module is built for")
set(Python3_EXECUTABLE ${TANGO_PYTHON_EXECUTABLE} CACHE FILEPATH "" FORCE)
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT TANGO_WITH_SIM)  # the robot build: no tango.sim, no tango.eval
  list(REMOVE_ITEM binding_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/bind_sim.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/bind_eval.cpp)
endif()
pybind11_add_module(_tango MODULE NO_EXTRAS ${binding_sources})  # no LTO: CI has 2 cores
target_include_directories(_tango PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
if(TANGO_WITH_SIM)
  target_link_libraries(_tango PRIVATE tango::eval nlohmann_json::nlohmann_json)
  target_compile_definitions(_tango PRIVATE TANGO_WITH_SIM=1)
else()
  target_link_libraries(_tango PRIVATE tango::nav nlohmann_json::nlohmann_json)
  target_compile_definitions(_tango PRIVATE TANGO_WITH_SIM=0)
endif()
set(TANGO_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/tango)
set_target_properties(_tango PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TANGO_PYTHON_PACKAGE_DIR})

# The pure-Python files sit next to the extension in the build tree, copied at each build.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tango/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/tango/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/tango/py.typed)
set(copied_package_files)
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${TANGO_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${file} ${TANGO_PYTHON_PACKAGE_DIR}/${name} DEPENDS ${file})
  list(APPEND copied_package_files ${TANGO_PYTHON_PACKAGE_DIR}/${name})
endforeach()
# `make python` / `cmake --build build --target python`: the importable package in the build tree.
add_custom_target(python ALL DEPENDS _tango ${copied_package_files})

# Debian's interpreter reads /usr/lib/python3/dist-packages (prefix /usr) and
# <prefix>/lib/python3.X/dist-packages (e.g. /usr/local).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_site lib/python3/dist-packages)
else()
  set(default_site lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(TANGO_PYTHON_INSTALL_DIR ${default_site} CACHE STRING "site-packages folder, relative to the install prefix")
if(TANGO_INSTALL)
  install(TARGETS _tango LIBRARY DESTINATION ${TANGO_PYTHON_INSTALL_DIR}/tango COMPONENT python)
  install(FILES ${package_files} DESTINATION ${TANGO_PYTHON_INSTALL_DIR}/tango COMPONENT python)
endif()

if(TANGO_BUILD_TESTS)
  add_test(NAME python_tests
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(python_test_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TANGO_EXE=$<TARGET_FILE:tango>")
  if(TANGO_SANITIZE)
    # The interpreter is not sanitized: preload the runtime; CPython's own allocations
    # at exit are not ours, so leak checking is off for this test only.
    list(APPEND python_test_env "LD_PRELOAD=${TANGO_ASAN_RUNTIME}"
         "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:abort_on_error=1"
         "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
  endif()
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT "${python_test_env}")
endif()

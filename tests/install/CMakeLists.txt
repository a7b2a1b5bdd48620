# A project of its own that uses an installed tango, as a user's would:
#   cmake -S tests/install -B <dir> -DCMAKE_PREFIX_PATH=<tango prefix>
# Run by tests/install/run.sh (CTest install_consumer).
cmake_minimum_required(VERSION 3.22)
project(tango_consumer LANGUAGES CXX)

find_package(tango QUIET COMPONENTS control nosuch)  # an unknown component: not found
if(tango_FOUND OR NOT tango_NOT_FOUND_MESSAGE MATCHES "unknown tango component 'nosuch'")
  message(FATAL_ERROR "find_package(tango COMPONENTS nosuch): found=${tango_FOUND} '${tango_NOT_FOUND_MESSAGE}'")
endif()
find_package(tango 0.1 REQUIRED COMPONENTS control)
# COMPONENTS control brings tango::core and tango::control only: nothing of the simulator.
foreach(target tango::sim tango::eval tango::topomap recast::recast assimp::assimp TBB::tbb)
  if(TARGET ${target})
    message(FATAL_ERROR "find_package(tango COMPONENTS control) defined ${target}")
  endif()
endforeach()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tango::control)

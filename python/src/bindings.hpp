#pragma once
// One bind function per stage, called in dependency order by module.cpp.
#include <pybind11/pybind11.h>

namespace tango::py_bind {

void bindCore(pybind11::module_& m);  // bind_core.cpp: configs, camera, poses, npy
void bindSim(pybind11::module_& m);   // bind_sim.cpp: tango.sim (scene, mesh import)

}  // namespace tango::py_bind

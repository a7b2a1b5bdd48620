#pragma once
// One bind function per stage, called in dependency order by module.cpp.
#include <pybind11/pybind11.h>

#include <memory>

#include "core/categories.hpp"

namespace tango::perception {
class Segmenter;
class SegmentMatcher;
}  // namespace tango::perception

namespace tango::py_bind {

void bindCore(pybind11::module_& m);        // bind_core.cpp: configs, camera, poses, observations, npy
void bindSim(pybind11::module_& m);         // bind_sim.cpp: tango.sim (scene, import, renderer, navmesh, episodes)
void bindPerception(pybind11::module_& m);  // bind_perception.cpp: tango.perception (segments, back-ends)
void bindTopomap(pybind11::module_& m);     // bind_topomap.cpp: tango.topomap (map, planner, localiser)
void bindControl(pybind11::module_& m);     // bind_control.cpp: tango.control (TANGO, RoboHop)
void bindNav(pybind11::module_& m);         // bind_nav.cpp: tango.nav (the Navigator)
void bindEval(pybind11::module_& m);        // bind_eval.cpp: tango.eval (world, episode runner; simulator builds)

// An instance id → category table from Python: None (→ null), a dict {id: category}, or
// anything with an `instances` list of objects with `id` and `category` (a sim.Scene).
std::shared_ptr<const InstanceCategories> categoriesFromPython(const pybind11::object& obj);

// The C++ back-end of a tango.perception.Segmenter / SegmentMatcher (tango.Error-free cast).
const perception::Segmenter& segmenterOf(const pybind11::handle& segmenter);
const perception::SegmentMatcher& segmentMatcherOf(const pybind11::handle& matcher);

}  // namespace tango::py_bind

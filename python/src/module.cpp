// The extension module tango._tango; python/tango/__init__.py re-exports it.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "core/error.hpp"

PYBIND11_MODULE(_tango, m) {
  m.doc() = "tango: object-level topometric visual navigation (C++ core)";
  // The one exception type of the library: bad input at an entry point.
  pybind11::register_exception<tango::Error>(m, "Error", PyExc_ValueError);
  tango::py_bind::bindCore(m);
#if TANGO_WITH_SIM
  tango::py_bind::bindSim(m);
#endif
  tango::py_bind::bindPerception(m);
  tango::py_bind::bindTopomap(m);
  tango::py_bind::bindControl(m);
  tango::py_bind::bindNav(m);
#if TANGO_WITH_SIM
  tango::py_bind::bindEval(m);
#endif
  m.attr("WITH_SIM") = static_cast<bool>(TANGO_WITH_SIM);
}

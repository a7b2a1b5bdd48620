// The extension module tango._tango; python/tango/__init__.py re-exports it.
#include <fmt/format.h>
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "core/error.hpp"
#include "core/logging.hpp"
#include "core/version.hpp"

PYBIND11_MODULE(_tango, m) {
  m.doc() = "tango: object-level topometric visual navigation (C++ core)";
  // The one exception type of the library: bad input at an entry point.
  pybind11::register_exception<tango::Error>(m, "Error", PyExc_ValueError);
  // PEP 440 local version: "0.1.0+<commit>" (the commit CMake configured from).
  m.attr("__version__") = fmt::format("{}+{}", tango::core::version(), tango::core::gitCommit());
  m.attr("__git_commit__") = std::string(tango::core::gitCommit());
  tango::core::configureLogging(false);  // the CLI's log style: "tango: warning: ..." on stderr
  tango::py_bind::bindCore(m);
  tango::py_bind::bindSim(m);
  tango::py_bind::bindPerception(m);
  tango::py_bind::bindTopomap(m);
  tango::py_bind::bindControl(m);
  tango::py_bind::bindEval(m);
}

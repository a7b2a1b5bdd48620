// The extension module tango._tango; python/tango/__init__.py re-exports it.
#include <fmt/format.h>
#include <pybind11/pybind11.h>

#include <filesystem>

#include "bindings.hpp"
#include "core/error.hpp"
#include "core/logging.hpp"
#include "core/version.hpp"

PYBIND11_MODULE(_tango, m) {
  m.doc() = "tango: object-level topometric visual navigation (C++ core)";
  // The one exception type of the library: bad input at an entry point.
  static pybind11::exception<tango::Error>& error = pybind11::register_exception<tango::Error>(m, "Error", PyExc_ValueError);
  // What the CLI reports as a user error is tango.Error here too (a path the system refuses:
  // a symlink loop, a name too long); an internal error says it is a bug.
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const std::filesystem::filesystem_error& e) {
      PyErr_SetString(error.ptr(), e.what());
    } catch (const tango::InternalError& e) {
      PyErr_SetString(PyExc_RuntimeError, (std::string("tango internal error (a bug in tango): ") + e.what()).c_str());
    }
  });
  // PEP 440 local version: "0.1.0+<commit>" (the commit CMake configured from).
  m.attr("__version__") = fmt::format("{}+{}", tango::core::version(), tango::core::gitCommit());
  m.attr("__git_commit__") = std::string(tango::core::gitCommit());
  tango::core::configureLogging(false);  // the CLI's log style: "tango: warning: ..." on stderr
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

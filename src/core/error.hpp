#pragma once
// Two kinds of failure, reported differently by the CLI and the Python module:
// - tango::Error: bad input at a public entry point (a user error). Messages name the
//   offending value and what was expected, e.g. "bev.cell_size_m = -0.1: expected > 0".
//   The CLI prints one "tango: error: ..." line and exits 1.
// - tango::InternalError: one of tango's own invariants failed (a bug). Never thrown for
//   bad input; the CLI reports it as a bug and exits 70 (EX_SOFTWARE).
#include <fmt/format.h>

#include <exception>
#include <stdexcept>
#include <string>

namespace tango {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// Throws tango::Error with a fmt-formatted message.
template <typename... Args>
[[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) {
  throw Error(fmt::format(format, std::forward<Args>(args)...));
}

// Throws tango::Error with the formatted message unless `ok`.
template <typename... Args>
void require(bool ok, fmt::format_string<Args...> format, Args&&... args) {
  if (!ok) throw Error(fmt::format(format, std::forward<Args>(args)...));
}

// Throws tango::InternalError with the formatted message unless `ok`: for tango's own
// invariants only, never for anything a user can pass in.
template <typename... Args>
void invariant(bool ok, fmt::format_string<Args...> format, Args&&... args) {
  if (!ok) throw InternalError(fmt::format(format, std::forward<Args>(args)...));
}

// What an exception that reached the top (the CLI's main, a Python binding) means.
// User: tango::Error, and what the environment refuses (std::filesystem errors on the
// user's paths, out of memory). Internal: everything else (InternalError, a library's
// exception tango should have turned into an Error, unknown types).
struct ErrorReport {
  bool internal = false;
  std::string message;
};
ErrorReport describeError(const std::exception_ptr& error);

inline constexpr int kExitUserError = 1;
inline constexpr int kExitInternalError = 70;  // EX_SOFTWARE

}  // namespace tango

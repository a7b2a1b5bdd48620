#pragma once
// The project version and the git commit it was configured from, for `tango --version`,
// `tango.__version__` and run reports. Both are fixed when CMake configures the build
// (cmake/TangoVersion.cmake): a commit made afterwards shows after the next configure.
#include <string_view>

namespace tango::core {

// CMake's project(VERSION), e.g. "0.1.0".
std::string_view version();
// `git rev-parse --short HEAD` at configure time; "unknown" outside a git checkout.
std::string_view gitCommit();

}  // namespace tango::core

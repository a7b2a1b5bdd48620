#pragma once
// The one-line message for a command line CLI11 rejected, with the nearest valid command
// or option when a word looks mistyped: "unknown command 'evla' for 'tango'; did you mean 'eval'?".
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace tango::app {

// `args` are the arguments after the program name, as given.
std::string describeParseError(CLI::App& app, const CLI::ParseError& error, const std::vector<std::string>& args);

}  // namespace tango::app

#pragma once
// One log style for the CLI, the library and the Python module: every message on stderr as
//   tango: warning: scene 'a' skipped: no floor
// the same shape as the CLI's "tango: error: ..." lines, so stdout keeps only results.
namespace tango::core {

// The pattern of every log line (spdlog syntax; the level name is coloured on a terminal).
inline constexpr const char* kLogPattern = "tango: %^%l%$: %v";

// Makes spdlog's default logger the stderr one with kLogPattern (once) and sets its
// level: debug when `verbose`, else info.
void configureLogging(bool verbose);

}  // namespace tango::core

#pragma once
// Command groups register themselves (one file per group, colmap-style table), so
// adding a group never touches main.cpp.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace tango::app {

using CommandSetup = std::function<void(CLI::App& app)>;

// Registers `setup`, which adds the group's subcommand(s) to the top-level app.
struct CommandRegistrar {
  CommandRegistrar(std::string name, CommandSetup setup);
};

// Adds every registered group, then checkOptionValues.
void setupAllCommands(CLI::App& app);

// Adds to every option of `app` and its subcommands the checks of its type
// (option_checks.cpp): integers plain decimal (unsigned ones non-negative and < 2^64),
// floating-point values finite, text values non-empty.
void checkOptionValues(CLI::App& app);

}  // namespace tango::app

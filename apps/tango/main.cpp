// `tango`: thin CLI over the library. Exit status: 0 success; 1 a user error (bad input,
// bad option, a path the system refuses): one "tango: error: ..." line on stderr; 70 an
// internal error (a bug in tango), reported as such.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <map>

#include "cli_suggest.hpp"
#include "command_registry.hpp"
#include "core/error.hpp"
#include "core/logging.hpp"
#include "core/version.hpp"

namespace tango::app {
namespace {
std::map<std::string, CommandSetup>& registry() {
  static std::map<std::string, CommandSetup> r;
  return r;
}

// One line of at most ~2000 characters: messages may quote a huge argument or a
// library's multi-line text. The end is kept too: it often says why.
std::string oneLine(std::string message) {
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  if (message.size() > 2000) message = message.substr(0, 1400) + " ... " + message.substr(message.size() - 500);
  return message;
}
}  // namespace

CommandRegistrar::CommandRegistrar(std::string name, CommandSetup setup) {
  registry().emplace(std::move(name), std::move(setup));
}

void setupAllCommands(CLI::App& app) {
  for (auto& [name, setup] : registry()) setup(app);
  checkOptionValues(app);
}

int reportUserError(const std::string& message) {
  std::fprintf(stderr, "tango: error: %s\n", oneLine(message).c_str());
  return kExitUserError;
}

}  // namespace tango::app

int main(int argc, char** argv) {
  using namespace tango;
  CLI::App app{"tango: object-level topometric visual navigation (TANGO, ICRA 2025)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", fmt::format("tango {} (commit {})", tango::core::version(), tango::core::gitCommit()));
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "debug logging (anywhere on the line: `tango map build -v ...`)");
  app.fallthrough();  // subcommands (made after this) take the top-level options too
  app.parse_complete_callback([&] { tango::core::configureLogging(verbose); });
  app::setupAllCommands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return app::reportUserError(app::describeParseError(app, e, std::vector<std::string>(argv + 1, argv + argc)));
  } catch (...) {
    const ErrorReport report = describeError(std::current_exception());
    if (!report.internal) return app::reportUserError(report.message);
    std::fprintf(stderr, "tango: internal error (a bug in tango, not in your input; please report it with the "
                         "command line): %s\n", app::oneLine(report.message).c_str());
    return kExitInternalError;
  }
  return 0;
}

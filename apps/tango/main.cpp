// `tango`: thin CLI over the library. Every failure on bad input is one line on stderr
// and a non-zero exit.
#include <cstdio>
#include <map>
#include <opencv2/core.hpp>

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
}  // namespace

CommandRegistrar::CommandRegistrar(std::string name, CommandSetup setup) {
  registry().emplace(std::move(name), std::move(setup));
}

void setupAllCommands(CLI::App& app) {
  for (auto& [name, setup] : registry()) setup(app);
}

}  // namespace tango::app

int main(int argc, char** argv) {
  CLI::App app{"tango: object-level topometric visual navigation (TANGO, ICRA 2025)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", fmt::format("tango {} (commit {})", tango::core::version(), tango::core::gitCommit()));
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "debug logging (anywhere on the line: `tango map build -v ...`)");
  app.fallthrough();  // subcommands (made after this) take the top-level options too
  app.parse_complete_callback([&] { tango::core::configureLogging(verbose); });
  tango::app::setupAllCommands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "tango: error: %s\n",
                 tango::app::describeParseError(app, e, std::vector<std::string>(argv + 1, argv + argc)).c_str());
    return e.get_exit_code();
  } catch (const tango::Error& e) {
    std::fprintf(stderr, "tango: error: %s\n", e.what());
    return 1;
  } catch (const cv::Exception& e) {
    std::fprintf(stderr, "tango: error: OpenCV: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tango: internal error: %s\n", e.what());
    return 2;
  }
  return 0;
}

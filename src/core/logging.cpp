#include "core/logging.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <mutex>

namespace tango::core {

void configureLogging(bool verbose) {
  static std::once_flag once;
  std::call_once(once, [] {
    auto logger = spdlog::stderr_color_mt("tango");
    logger->set_pattern(kLogPattern);
    spdlog::set_default_logger(std::move(logger));
  });
  spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::info);
}

}  // namespace tango::core

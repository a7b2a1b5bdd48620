#pragma once
// A progress bar for long runs, on stderr: a redrawn line on a terminal, a line every
// 10 % otherwise (logs, CI). Thread-safe: workers call tick() concurrently.
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace tango {

class ProgressBar {
 public:
  ProgressBar(std::size_t total, std::string label, bool enabled = true);
  ~ProgressBar();
  // Marks `n` more items done; `status` (e.g. "success 71%") is shown after the count.
  void tick(std::size_t n = 1, const std::string& status = "");
  void finish();

 private:
  void draw(std::size_t done, const std::string& status, bool final);
  std::size_t total_;
  std::string label_;
  bool enabled_;
  bool tty_;
  std::atomic<std::size_t> done_{0};
  std::size_t last_decile_ = 0;
  std::size_t last_printed_ = static_cast<std::size_t>(-1);
  bool finished_ = false;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace tango

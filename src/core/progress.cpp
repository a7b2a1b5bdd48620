#include "core/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace tango {

ProgressBar::ProgressBar(std::size_t total, std::string label, bool enabled)
    : total_(total), label_(std::move(label)), enabled_(enabled && total > 0), tty_(::isatty(2) != 0),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::tick(std::size_t n, const std::string& status) {
  const std::size_t done = done_.fetch_add(n) + n;
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  draw(done, status, false);
}

void ProgressBar::finish() {
  std::lock_guard lock(mutex_);
  if (!enabled_ || finished_) return;
  finished_ = true;
  draw(done_.load(), "", true);
}

void ProgressBar::draw(std::size_t done, const std::string& status, bool final) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double frac = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  const std::size_t decile = static_cast<std::size_t>(frac * 10.0);
  if (!tty_ && !final && decile <= last_decile_) return;
  if (!tty_ && final && done == last_printed_) return;  // the 100 % line is already out
  last_decile_ = decile;
  last_printed_ = done;
  const double eta = done > 0 ? elapsed * (static_cast<double>(total_) - static_cast<double>(done)) / done : 0.0;
  constexpr int kWidth = 28;
  const int filled = static_cast<int>(frac * kWidth);
  const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
  const std::string line = fmt::format("{} [{}] {}/{} {}{}elapsed {:.0f}s eta {:.0f}s", label_, bar, done, total_,
                                       status, status.empty() ? "" : "  ", elapsed, eta);
  if (tty_)
    std::fprintf(stderr, "\r%s\033[K%s", line.c_str(), final ? "\n" : "");
  else
    std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
}

}  // namespace tango

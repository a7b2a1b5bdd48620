#include "eval/results_store.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/error.hpp"
#include "core/json_reader.hpp"

namespace tango::eval {
namespace {

// Parses every complete line; returns the byte length of the valid prefix (a torn last
// line without its newline is excluded). Resuming and reporting both read through here,
// so they agree: a run that appears twice is an error naming both lines (two writers
// without the folder lock, or files concatenated by hand), never counted twice.
std::vector<EpisodeResult> parseLines(const std::string& text, const std::string& origin, std::size_t& valid_bytes) {
  std::vector<EpisodeResult> out;
  std::unordered_map<std::string, std::size_t> line_of_key;
  std::size_t pos = 0, line_no = 0;
  valid_bytes = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    ++line_no;
    if (nl == std::string::npos) break;  // torn last line: the run did not finish
    const std::string line = text.substr(pos, nl - pos);
    if (!line.empty()) {
      try {
        out.push_back(episodeResultFromJson(parseJsonText(line, "not a JSON result line")));
      } catch (const Error& e) {
        fail("{}:{}: {}", origin, line_no, e.what());
      }
      const auto [it, inserted] = line_of_key.emplace(out.back().key.str(), line_no);
      require(inserted, "{}:{}: run '{}' is already on line {}: keep one of the two lines", origin, line_no,
              out.back().key.str(), it->second);
    }
    pos = nl + 1;
    valid_bytes = pos;
  }
  return out;
}

}  // namespace

std::vector<EpisodeResult> readResults(const std::filesystem::path& path) {
  std::size_t valid = 0;
  return parseLines(readTextFile(path.string()), path.string(), valid);
}

ResultsStore::ResultsStore(std::filesystem::path path) : path_(std::move(path)) {
  if (!path_.parent_path().empty()) std::filesystem::create_directories(path_.parent_path());
  std::size_t valid = 0;
  if (std::filesystem::exists(path_)) {
    const std::string text = readTextFile(path_.string());
    results_ = parseLines(text, path_.string(), valid);
    if (valid < text.size()) std::filesystem::resize_file(path_, valid);  // drop the torn line
  }
  for (std::size_t i = 0; i < results_.size(); ++i) index_.emplace(results_[i].key.str(), i);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  require(fd_ >= 0, "cannot open '{}' for appending: {}", path_.string(), std::strerror(errno));
}

ResultsStore::~ResultsStore() {
  if (fd_ >= 0) ::close(fd_);
}

bool ResultsStore::contains(const RunKey& key) const {
  std::lock_guard lock(mutex_);
  return index_.count(key.str()) != 0;
}

void ResultsStore::append(const EpisodeResult& result) {
  const std::string line = toJson(result).dump() + "\n";
  std::lock_guard lock(mutex_);
  require(index_.count(result.key.str()) == 0, "run '{}' is already in {}", result.key.str(), path_.string());
  const ssize_t written = ::write(fd_, line.data(), line.size());
  require(written == static_cast<ssize_t>(line.size()), "write to '{}' failed: {}", path_.string(),
          std::strerror(errno));
  ::fsync(fd_);
  index_.emplace(result.key.str(), results_.size());
  results_.push_back(result);
}

std::vector<EpisodeResult> ResultsStore::results() const {
  std::lock_guard lock(mutex_);
  return results_;
}

}  // namespace tango::eval

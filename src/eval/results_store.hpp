#pragma once
// results.jsonl: one JSON line per finished run, appended atomically (one O_APPEND
// write + fsync per line), so an interrupted evaluation resumes where it stopped:
// finished runs are skipped, nothing is lost or duplicated. A torn last line (the
// process died mid-write) is dropped on open; damage anywhere else is an error.
#include <filesystem>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "eval/episode_result.hpp"

namespace tango::eval {

class ResultsStore {
 public:
  // Opens (creating if needed) `path` and loads its finished runs.
  explicit ResultsStore(std::filesystem::path path);
  ~ResultsStore();
  ResultsStore(const ResultsStore&) = delete;
  ResultsStore& operator=(const ResultsStore&) = delete;

  bool contains(const RunKey& key) const;
  // Appends one line; thread-safe. tango::Error if the key is already stored.
  void append(const EpisodeResult& result);
  // All results, in file order.
  std::vector<EpisodeResult> results() const;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  mutable std::mutex mutex_;
  std::vector<EpisodeResult> results_;
  std::unordered_map<std::string, std::size_t> index_;
};

// Reads a results.jsonl without opening it for writing (reports).
std::vector<EpisodeResult> readResults(const std::filesystem::path& path);

}  // namespace tango::eval

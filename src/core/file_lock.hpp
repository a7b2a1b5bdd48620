#pragma once
// An exclusive lock on a folder's lock file (flock), held while the object lives. The
// kernel drops it when the process ends in any way (kill -9 included), so a crashed run
// never leaves a stale lock behind; the lock file itself stays (it is empty).
#include <filesystem>
#include <string>

namespace tango {

class FileLock {
 public:
  // Creates `path` if needed and locks it without waiting. tango::Error "<what> is in use
  // by another tango process" if another process (or another FileLock) holds it.
  FileLock(std::filesystem::path path, const std::string& what);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace tango

#pragma once
// Writes that never leave a half-written file or folder behind: content goes to a
// temporary sibling ".<name>.tmp-<pid>-<n>" first and is renamed into place only when
// complete. A process killed mid-write leaves its temporaries behind; the next tango run
// that writes into the same folder removes those of processes that no longer exist.
#include <filesystem>
#include <string>

#include "core/image_io.hpp"  // readImage and writeImageAtomic used to live here

namespace tango {

// Writes `bytes` to `path` atomically (temp file in the same folder, then rename).
void writeFileAtomic(const std::filesystem::path& path, const std::string& bytes);

// A temporary name next to `path`, unique per process and call.
std::filesystem::path temporarySibling(const std::filesystem::path& path);

// Removes the temporaries in `dir` whose writing process no longer exists. Runs once per
// folder and process (later calls return at once); a process id reused by a live process
// keeps its temporaries (they are removed once it is gone).
void removeStaleTemporaries(const std::filesystem::path& dir);
// The same for `dir` and every folder below it (symlinks not followed), each swept now
// even if this process swept it before: for a folder written into in place (eval
// results) whose subfolders a resumed run may never write again.
void removeStaleTemporariesBelow(const std::filesystem::path& dir);

// A folder built under a temporary name and moved into place by commit(). If the
// object is destroyed without commit() (an exception), the temporary folder is removed.
// The folder gets the marker of `kind` (output_dir.hpp); an existing folder at the
// final path is replaced only if it is empty or holds the same marker.
class AtomicDir {
 public:
  // tango::Error at once if `final_path` exists and may not be replaced.
  AtomicDir(std::filesystem::path final_path, std::string kind);
  ~AtomicDir();
  AtomicDir(const AtomicDir&) = delete;
  AtomicDir& operator=(const AtomicDir&) = delete;

  const std::filesystem::path& path() const { return tmp_; }  // write here
  // Replaces the folder at the final path (checked again) with the temporary one.
  void commit();

 private:
  std::filesystem::path final_;
  std::string kind_;
  std::filesystem::path tmp_;
  bool committed_ = false;
};

}  // namespace tango

#include "core/atomic_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <fstream>
#include <mutex>
#include <set>
#include <vector>

#include "core/error.hpp"
#include "core/output_dir.hpp"

namespace fs = std::filesystem;

namespace tango {
namespace {

constexpr const char* kTempInfix = ".tmp-";

// The writer's process id if `name` is a temporary name (".<x>.tmp-<pid>-<n>"), else 0.
pid_t temporaryOwner(const std::string& name) {
  if (name.size() < 2 || name[0] != '.') return 0;
  const std::size_t at = name.rfind(kTempInfix);
  if (at == std::string::npos || at == 0) return 0;
  const std::size_t dash = name.find('-', at + 5);
  if (dash == std::string::npos || dash == at + 5) return 0;
  long long pid = 0;
  for (std::size_t i = at + 5; i < dash; ++i) {
    if (name[i] < '0' || name[i] > '9' || pid > 1'000'000'000) return 0;
    pid = pid * 10 + (name[i] - '0');
  }
  for (std::size_t i = dash + 1; i < name.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return 0;
  return dash + 1 < name.size() ? static_cast<pid_t>(pid) : 0;
}

bool processExists(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

}  // namespace

fs::path temporarySibling(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  return path.parent_path() /
         fmt::format(".{}{}{}-{}", path.filename().string(), kTempInfix, ::getpid(), counter.fetch_add(1));
}

namespace {

// Removes `dir`'s temporaries of dead processes; `force`: even if this process swept it.
void sweepTemporaries(const fs::path& dir, bool force) {
  static std::mutex mutex;
  static std::set<fs::path> swept;
  const fs::path key = dir.empty() ? fs::path(".") : dir;
  {
    std::lock_guard lock(mutex);
    if (!swept.insert(key).second && !force) return;
  }
  std::error_code ec;
  for (fs::directory_iterator it(key, ec), end; !ec && it != end; it.increment(ec)) {
    const pid_t owner = temporaryOwner(it->path().filename().string());
    if (owner > 0 && owner != ::getpid() && !processExists(owner)) {
      std::error_code rm;
      fs::remove_all(it->path(), rm);  // best effort: another run may be removing it too
    }
  }
}

}  // namespace

void removeStaleTemporaries(const fs::path& dir) { sweepTemporaries(dir, false); }

void removeStaleTemporariesBelow(const fs::path& dir) {
  sweepTemporaries(dir, true);
  std::vector<fs::path> folders;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory(ec) && !it->is_symlink(ec) && temporaryOwner(it->path().filename().string()) == 0)
      folders.push_back(it->path());
  for (const fs::path& f : folders) sweepTemporaries(f, true);
}

void writeFileAtomic(const fs::path& path, const std::string& bytes) {
  if (!path.parent_path().empty()) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    require(!ec, "cannot create folder '{}': {}", path.parent_path().string(), ec.message());
  }
  removeStaleTemporaries(path.parent_path());
  const fs::path tmp = temporarySibling(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    require(out.good(), "cannot write '{}'", tmp.string());
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out.good()) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      fail("write to '{}' failed (disk full?)", path.string());
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code rm;
    fs::remove(tmp, rm);
    fail("cannot move '{}' into place: {}", path.string(), ec.message());
  }
}

AtomicDir::AtomicDir(fs::path final_path, std::string kind) : final_(std::move(final_path)), kind_(std::move(kind)) {
  require(!final_.filename().empty() && final_.filename() != "." && final_.filename() != "..",
          "output folder path '{}' has no name", final_.string());
  requireReplaceable(final_, kind_);
  std::error_code ec;
  if (!final_.parent_path().empty()) fs::create_directories(final_.parent_path(), ec);
  require(!ec, "cannot create folder '{}': {}", final_.parent_path().string(), ec.message());
  removeStaleTemporaries(final_.parent_path());
  tmp_ = temporarySibling(final_);
  fs::create_directories(tmp_, ec);
  require(!ec, "cannot create folder '{}': {}", tmp_.string(), ec.message());
  writeOutputMarker(tmp_, kind_);
}

AtomicDir::~AtomicDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void AtomicDir::commit() {
  invariant(!committed_, "AtomicDir '{}' committed twice", final_.string());
  requireReplaceable(final_, kind_);  // it may have appeared while we worked
  std::error_code ec;
  if (fs::exists(final_, ec)) {
    // Move the old folder aside first so a failure never leaves neither.
    const fs::path old = temporarySibling(final_);
    fs::rename(final_, old, ec);
    require(!ec, "cannot replace '{}': {}", final_.string(), ec.message());
    fs::rename(tmp_, final_, ec);
    if (ec) {
      std::error_code back;
      fs::rename(old, final_, back);
      fail("cannot move '{}' into place: {}", final_.string(), ec.message());
    }
    fs::remove_all(old, ec);
  } else {
    fs::rename(tmp_, final_, ec);
    require(!ec, "cannot move '{}' into place: {}", final_.string(), ec.message());
  }
  committed_ = true;
}

}  // namespace tango

#include "core/file_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace tango {

FileLock::FileLock(std::filesystem::path path, const std::string& what) {
  // No O_TRUNC and no rename: every process must open the same inode.
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  require(fd_ >= 0, "cannot open lock file '{}': {}", path.string(), std::strerror(errno));
  // flock locks belong to the open file description: a second FileLock on the same file
  // in this process conflicts too, as a second process would.
  int r = 0;
  while ((r = ::flock(fd_, LOCK_EX | LOCK_NB)) != 0 && errno == EINTR) {
  }
  if (r != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    require(err != EWOULDBLOCK, "{} is in use by another tango process (lock '{}'); wait for it to finish", what,
            path.string());
    fail("cannot lock '{}': {}", path.string(), std::strerror(err));
  }
}

FileLock::~FileLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace tango

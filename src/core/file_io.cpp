#include "core/file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace tango {
namespace {

// Closes the descriptor on every path out of readFile.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string readFile(const std::filesystem::path& path, std::size_t max_bytes) {
  const std::string p = path.string();
  require(!p.empty(), "cannot read '': empty path");
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below anyway.
  const Fd f{::open(p.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (f.fd < 0) {
    const int err = errno;
    if (err == ENOENT) fail("'{}' does not exist", p);
    fail("cannot read '{}': {}", p, std::strerror(err));
  }
  struct stat st {};
  require(::fstat(f.fd, &st) == 0, "cannot read '{}': {}", p, std::strerror(errno));
  require(!S_ISDIR(st.st_mode), "cannot read '{}': it is a folder, expected a file", p);
  require(S_ISREG(st.st_mode), "cannot read '{}': not a regular file (a device, FIFO or socket)", p);
  require(static_cast<std::uint64_t>(st.st_size) <= max_bytes, "cannot read '{}': {} bytes, more than the {} allowed",
          p, st.st_size, max_bytes);
  std::string bytes(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t done = 0;
  while (true) {
    if (done == bytes.size()) {
      // The file may have grown since fstat: read on, up to one byte past the bound.
      if (bytes.size() > max_bytes) break;
      bytes.resize(std::min(max_bytes + 1, std::max<std::size_t>(2 * bytes.size(), 4096)));
    }
    const ssize_t n = ::read(f.fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    require(n >= 0, "cannot read '{}': {}", p, std::strerror(errno));
    if (n == 0) break;
    done += static_cast<std::size_t>(n);
  }
  require(done <= max_bytes, "cannot read '{}': more than the {} bytes allowed", p, max_bytes);
  bytes.resize(done);
  return bytes;
}

std::string readTextFile(const std::string& path) { return readFile(path, kMaxTextFileBytes); }

}  // namespace tango

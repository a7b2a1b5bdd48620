#include "sim/isolated_call.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

#include "core/error.hpp"

namespace tango::sim::detail {
namespace {

// Reply framing: one status byte ('k' result, 'e' error message), then the payload.
void writeAll(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // parent gone: nothing left to do
    done += static_cast<std::size_t>(n);
  }
}

[[noreturn]] void childMain(int fd, const std::function<std::string()>& work) {
  std::string reply;
  try {
    reply = "k";
    reply += work();
  } catch (const std::exception& e) {
    reply = "e";
    reply += e.what();
  } catch (...) {
    reply = "eunknown exception";
  }
  writeAll(fd, reply);
  ::close(fd);
  ::_exit(0);  // no atexit handlers or static destructors of the parent's state
}

}  // namespace

std::string runIsolated(const std::function<std::string()>& work, double timeout_s, const std::string& what) {
  int fds[2];
  require(::pipe(fds) == 0, "{}: cannot create a pipe: {}", what, std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    fail("{}: cannot fork: {}", what, std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    childMain(fds[1], work);
  }
  ::close(fds[1]);

  // Read while the child writes (a reply can exceed the pipe buffer), up to the deadline.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::string reply;
  bool timed_out = false;
  char buf[1 << 16];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) continue;
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // EOF: the child finished or died
    reply.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  require(!timed_out, "{}: not finished after {} s (corrupt file?); stopped", what, timeout_s);
  require(!WIFSIGNALED(status), "{}: the parser crashed (signal {}: {}); the file is probably corrupt", what,
          WIFSIGNALED(status) ? WTERMSIG(status) : 0, WIFSIGNALED(status) ? strsignal(WTERMSIG(status)) : "");
  require(!reply.empty(), "{}: the parser exited without a result (status {})", what, status);
  if (reply[0] == 'e') throw Error(reply.substr(1));
  return reply.substr(1);
}

}  // namespace tango::sim::detail

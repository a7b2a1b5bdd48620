#include "sim/isolated_call.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <new>

#include "core/error.hpp"

// In a sanitizer build, the handler the parent installed for a sanitizer's fatal report
// (libFuzzer's: "save the input as a crash") must not run in the child; weak, so it is
// null in other builds.
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace tango::sim::detail {
namespace {

// The child dies of a crash quietly: the parent's crash handlers (a sanitizer's, a
// fuzzer's, Python's faulthandler) are for the parent's own code, and the parent reports
// the child's death as an error naming the file.
void resetCrashHandlers() {
  for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL, SIGTRAP, SIGALRM, SIGTERM, SIGINT})
    ::signal(sig, SIG_DFL);
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
}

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

// The child's current address-space size (VmSize), bytes; 0 if /proc cannot tell.
std::size_t addressSpaceBytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0;
  unsigned long pages = 0;
  const int n = std::fscanf(f, "%lu", &pages);
  std::fclose(f);
  return n == 1 ? pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE)) : 0;
}

// Caps the child's address space at what it inherited plus `extra` bytes: an allocation
// past that fails in the child (bad_alloc) instead of taking the machine's memory. The
// inherited size is the base because it can be anything (a big parent; the shadow
// memory a sanitizer reserves).
void limitMemory(std::size_t extra) {
  if (extra == 0) return;
  const std::size_t base = addressSpaceBytes();
  if (base == 0) return;
  rlimit limit{};
  limit.rlim_cur = limit.rlim_max = static_cast<rlim_t>(base + extra);
  ::setrlimit(RLIMIT_AS, &limit);
}

[[noreturn]] void childMain(int fd, const std::function<std::string()>& work, const IsolationLimits& limits,
                            const std::string& what) {
  std::string reply;
  resetCrashHandlers();
  try {
    limitMemory(limits.memory_bytes);
    const std::string result = work();
    writeAll(fd, "k");  // status and payload written apart: no second copy of a big result
    writeAll(fd, result);
    ::close(fd);
    ::_exit(0);
  } catch (const std::bad_alloc&) {
    reply = fmt::format("e{}: the parser needed more than its {} MiB memory limit (corrupt file?); stopped", what,
                        limits.memory_bytes >> 20);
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

std::string runIsolated(const std::function<std::string()>& work, const IsolationLimits& limits,
                        const std::string& what) {
  require(std::isfinite(limits.timeout_s) && limits.timeout_s > 0, "{}: timeout {} s: expected > 0", what,
          limits.timeout_s);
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
    childMain(fds[1], work, limits, what);
  }
  ::close(fds[1]);

  // Read while the child writes (a reply can exceed the pipe buffer), up to the deadline.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limits.timeout_s);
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
  require(!timed_out, "{}: not finished after {} s (corrupt file?); stopped", what, limits.timeout_s);
  require(!WIFSIGNALED(status), "{}: the parser crashed (signal {}: {}); the file is probably corrupt", what,
          WIFSIGNALED(status) ? WTERMSIG(status) : 0, WIFSIGNALED(status) ? strsignal(WTERMSIG(status)) : "");
  require(!reply.empty(), "{}: the parser exited without a result (status {})", what, status);
  if (reply[0] == 'e') throw Error(reply.substr(1));
  return reply.substr(1);
}

}  // namespace tango::sim::detail

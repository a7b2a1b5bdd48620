#pragma once
// Small helpers shared by the test suites: scratch folders and raw file bytes.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "core/hash.hpp"

namespace tango::test {

// The build folder these tests belong to (compiled into tests/test_util.cpp only, so that
// every other test file compiles the same in any build folder and ccache can share it).
const std::string& binaryDir();

// <tmp>/tango_tests/<hash of the build folder>: the suites of two builds running at once
// (two checkouts, or the sanitizer build beside the normal one) never share a folder.
inline std::filesystem::path testRoot() {
  return std::filesystem::temp_directory_path() / "tango_tests" / fmt::format("{:016x}", fnv1a64(binaryDir()));
}

// A fresh, empty folder for the current test: testRoot()/<suite>.<test>/<name>.
inline std::filesystem::path tempDir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path p = testRoot() / (std::string(info->test_suite_name()) + "." + info->name()) / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

// A fresh folder for fixtures shared by the tests of one process (CTest runs tests in
// parallel, one process each): testRoot()/<name>-<pid>, removed when the process exits.
inline const std::filesystem::path& processFixtureDir(const std::string& name) {
  struct Owned {
    std::filesystem::path path;
    ~Owned() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static std::map<std::string, Owned> dirs;  // destroyed at exit, after the tests
  Owned& d = dirs[name];
  if (d.path.empty()) {
    d.path = testRoot() / (name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(d.path);
    std::filesystem::create_directories(d.path);
  }
  return d.path;
}

// The message of the tango::Error `f` throws; a test failure (and "") if it throws none.
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a tango::Error";
  return "";
}

inline std::string readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void writeBytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
}

// The message of the tango::Error (or other exception) `call` throws; "no error" if none.
template <class F>
std::string errorMessage(const F& call) {
  try {
    call();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

// Path of the built `tango` executable and of the source tree (compiled in by CMake).
inline std::string tangoExe() { return binaryDir() + "/bin/tango"; }
inline std::filesystem::path sourceDir() { return TANGO_SOURCE_DIR; }

// Runs `tango ARGS` (the built binary) in a shell; stdout and stderr are captured together.
struct CommandRun {
  int exit_code = -1;
  std::string output;
};
// A failed command: non-zero exit and a "tango: error: ..." line containing `needle`
// (the only line unless other output, such as warnings, may come first).
inline void expectCommandError(const CommandRun& r, const std::string& needle, bool only_line = true) {
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("tango: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(needle), std::string::npos) << r.output;
  if (only_line) {
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
}

inline CommandRun runTango(const std::string& args) {
  CommandRun r;
  FILE* pipe = ::popen((tangoExe() + " " + args + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 512> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace tango::test

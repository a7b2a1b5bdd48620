#pragma once
// The tiny ONNX models of tools/make_test_models.py, generated once per test run with
// the Debian python3-onnx. Generation failing fails the test (never a silent skip).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <mutex>
#include <string>
#include <unistd.h>

#include "core/error.hpp"

namespace tango::test {

inline std::filesystem::path sourceDir() {
  if (const char* s = std::getenv("TANGO_SOURCE_DIR")) return s;
  // This header lives in <source>/tests/perception/dnn/.
  return std::filesystem::path(__FILE__).parent_path().parent_path().parent_path().parent_path();
}

// Folder holding the generated models; ADD_FAILURE + empty path if python3-onnx fails.
inline std::filesystem::path testModels() {
  static std::once_flag once;
  static std::filesystem::path dir;
  static std::string error;
  std::call_once(once, [] {
    const char* py = std::getenv("TANGO_PYTHON");
    const std::string python = py ? py : "/usr/bin/python3";
    const auto out = std::filesystem::temp_directory_path() / "tango_tests" /
                     fmt::format("dnn_models_{}", static_cast<long>(::getpid()));
    const auto script = sourceDir() / "tools" / "make_test_models.py";
    const std::string cmd = fmt::format("'{}' '{}' '{}'", python, script.string(), out.string());
    const int rc = std::system(cmd.c_str());
    if (rc != 0)
      error = fmt::format("'{}' failed (exit {}): the dnn tests need python3-onnx (scripts/install-deps.sh)", cmd, rc);
    else
      dir = out;
  });
  if (!error.empty()) ADD_FAILURE() << error;
  return dir;
}

inline std::string testModel(const std::string& name) { return (testModels() / name).string(); }

// Expects `f` to throw tango::Error whose message contains every one of `parts`.
template <class F>
void expectErrorContaining(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "expected tango::Error";
  } catch (const tango::Error& e) {
    for (const auto& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}

}  // namespace tango::test

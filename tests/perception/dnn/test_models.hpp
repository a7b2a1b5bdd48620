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
#include "test_util.hpp"

namespace tango::test {

// Folder holding the generated models; ADD_FAILURE + empty path if python3-onnx fails.
// CTest runs every test in its own process, so the models are generated once per version
// of the script (the folder is named after its hash) into a temporary folder that is
// renamed into place, which also keeps concurrent test processes apart.
inline std::filesystem::path testModels() {
  static std::once_flag once;
  static std::filesystem::path dir;
  static std::string error;
  std::call_once(once, [] {
    const char* py = std::getenv("TANGO_PYTHON");
    const std::string python = py ? py : "/usr/bin/python3";
    const auto script = sourceDir() / "tools" / "make_test_models.py";
    const std::string text = readBytes(script);
    if (text.empty()) {
      error = fmt::format("cannot read '{}'", script.string());
      return;
    }
    const auto root = std::filesystem::temp_directory_path() / "tango_tests";
    const auto final_dir = root / fmt::format("dnn_models_{:016x}", std::hash<std::string>{}(text));
    if (std::filesystem::exists(final_dir / "DONE")) {
      dir = final_dir;
      return;
    }
    const auto tmp = root / fmt::format("dnn_models_tmp_{}", static_cast<long>(::getpid()));
    std::filesystem::remove_all(tmp);
    const std::string cmd = fmt::format("'{}' '{}' '{}'", python, script.string(), tmp.string());
    const int rc = std::system(cmd.c_str());
    if (rc != 0) {
      error = fmt::format("'{}' failed (exit {}): the dnn tests need python3-onnx (scripts/install-deps.sh)", cmd, rc);
      return;
    }
    writeBytes(tmp / "DONE", "ok");
    std::error_code ec;
    std::filesystem::rename(tmp, final_dir, ec);  // fails if another process got there first
    if (ec) std::filesystem::remove_all(tmp, ec);
    dir = final_dir;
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

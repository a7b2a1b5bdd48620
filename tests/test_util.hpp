#pragma once
// Small helpers shared by the test suites: scratch folders and raw file bytes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tango::test {

// A fresh, empty folder for the current test: <tmp>/tango_tests/<suite>.<test>/<name>.
inline std::filesystem::path tempDir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path p = std::filesystem::temp_directory_path() / "tango_tests" /
                            (std::string(info->test_suite_name()) + "." + info->name()) / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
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

// Path of the built `tango` executable: $TANGO_BINARY_DIR/bin/tango, else bin/tango beside
// the test executable's folder (build/tests/x_tests → build/bin/tango), as CTest's
// gtest_discover_tests does not always pass the ENVIRONMENT property.
inline std::string tangoExe() {
  if (const char* b = std::getenv("TANGO_BINARY_DIR")) return std::string(b) + "/bin/tango";
  return (std::filesystem::read_symlink("/proc/self/exe").parent_path().parent_path() / "bin" / "tango").string();
}

}  // namespace tango::test

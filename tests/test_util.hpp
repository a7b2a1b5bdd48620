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

// Path of the built `tango` executable (set by CTest through TANGO_BINARY_DIR).
inline std::string tangoExe() {
  const char* b = std::getenv("TANGO_BINARY_DIR");
  return std::string(b ? b : ".") + "/bin/tango";
}

}  // namespace tango::test

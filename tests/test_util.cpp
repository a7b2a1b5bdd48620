#include "test_util.hpp"

namespace tango::test {

const std::string& binaryDir() {
  static const std::string dir = TANGO_BINARY_DIR;
  return dir;
}

}  // namespace tango::test

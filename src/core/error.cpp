#include "core/error.hpp"

#include <filesystem>
#include <new>

namespace tango {

ErrorReport describeError(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const Error& e) {
    return {false, e.what()};
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave (a symlink loop, a name too long, no permission): their input.
    return {false, e.what()};
  } catch (const std::bad_alloc&) {
    return {false, "out of memory"};
  } catch (const std::exception& e) {
    return {true, e.what()};
  } catch (...) {
    return {true, "unknown exception"};
  }
}

}  // namespace tango

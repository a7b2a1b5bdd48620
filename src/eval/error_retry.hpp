#pragma once
// Runs recorded as errors are retried when an evaluation resumes: an error is a problem
// of the setup or of the code (a missing file, a bug), not of navigation, so after the
// fix the rerun must run them again rather than skip them as finished.
#include <filesystem>

namespace tango::eval {

// Removes the "error" lines of `results_file` (atomically: temp file + rename) and returns
// how many there were; 0 and no write when there are none or the file does not exist.
// tango::Error on a damaged file, as readResults.
int dropErrorRuns(const std::filesystem::path& results_file);

}  // namespace tango::eval

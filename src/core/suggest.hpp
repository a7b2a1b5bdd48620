#pragma once
// "Did you mean ...?" for mistyped names: CLI commands and options, setting keys.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tango::core {

// Edits (insert, delete, substitute, swap two neighbours) that turn `a` into `b`
// (optimal string alignment distance): "evla" -> "eval" is 1.
int editDistance(std::string_view a, std::string_view b);

// The candidate nearest to `word`, if it is near enough to be a typo of it: at most
// 1 + size/4 edits (capped at 3), so "biuld" finds "build" but "xyz" finds nothing.
// Ties go to the earlier candidate.
std::optional<std::string> closestName(std::string_view word, const std::vector<std::string>& candidates);

// "; did you mean 'build'?" when closestName finds one, else "".
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace tango::core

#pragma once
// Start difficulty of an episode (docs/reference.md §3.5): the teach pose closest to 3 m
// (easy) or 5 m (hard) geodesic from the goal, or the teach start (full).
#include "core/enum_names.hpp"

namespace tango::sim {

enum class Difficulty { kEasy, kHard, kFull };
const EnumNames<Difficulty>& enumNames(Difficulty);  // easy | hard | full

}  // namespace tango::sim

#pragma once
// Eval's own enumerated settings, each with one name table (core/enum_names.hpp) that
// parses configs and CLI options, lists the names in --help and names them in results
// and reports. The run's controller and goal source are the Navigator's (nav/nav_modes.hpp),
// its difficulty the episode's (sim/difficulty.hpp).
#include "core/enum_names.hpp"

namespace tango::eval {

// Which object a run drives to.
enum class GoalKind {
  kTeach,  // the goal at the end of the teach run
  kAlt,    // an object seen near the end of the teach run but not driven to (docs/reference.md §14.1)
};

// No-gt runs: whether the localiser is given the start pose's nearest teach image.
enum class StartImage {
  kKnown,    // given (the reference's setup)
  kUnknown,  // not given: the first step searches the whole map, as on a robot
};

const EnumNames<GoalKind>& enumNames(GoalKind);
const EnumNames<StartImage>& enumNames(StartImage);

}  // namespace tango::eval

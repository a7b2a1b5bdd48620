#include "eval/eval_modes.hpp"

namespace tango::eval {

const EnumNames<GoalKind>& enumNames(GoalKind) {
  static const EnumNames<GoalKind> k("goals", {{GoalKind::kTeach, "teach"}, {GoalKind::kAlt, "alt"}});
  return k;
}

const EnumNames<StartImage>& enumNames(StartImage) {
  static const EnumNames<StartImage> k("start image", {{StartImage::kKnown, "known"}, {StartImage::kUnknown, "unknown"}});
  return k;
}

}  // namespace tango::eval

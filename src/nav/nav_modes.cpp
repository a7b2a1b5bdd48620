#include "nav/nav_modes.hpp"

namespace tango::nav {

const EnumNames<ControllerKind>& enumNames(ControllerKind) {
  static const EnumNames<ControllerKind> k("controller", {{ControllerKind::kTango, "tango"},
                                                          {ControllerKind::kTangoNoSwitch, "tango-noswitch"},
                                                          {ControllerKind::kRoboHop, "robohop"}});
  return k;
}

const EnumNames<GoalSourceKind>& enumNames(GoalSourceKind) {
  // "no-gt" is how eval's results and configs spell the topological source.
  static const EnumNames<GoalSourceKind> k("goal source", {{GoalSourceKind::kGtMetric, "gt-metric"},
                                                           {GoalSourceKind::kGtTopological, "gt-topological"},
                                                           {GoalSourceKind::kTopological, "topological"},
                                                           {GoalSourceKind::kTopological, "no-gt", true}});
  return k;
}

const EnumNames<LocalizationStatus>& enumNames(LocalizationStatus) {
  static const EnumNames<LocalizationStatus> k("localization", {{LocalizationStatus::kLocalized, "localized"},
                                                                {LocalizationStatus::kRelocalized, "relocalized"},
                                                                {LocalizationStatus::kLost, "lost"}});
  return k;
}

}  // namespace tango::nav

#include "nav/nav_modes.hpp"

namespace tango::nav {

const EnumNames<ControllerKind>& enumNames(ControllerKind) {
  static const EnumNames<ControllerKind> k("controller", {{ControllerKind::kRoboHop, "robohop"},
                                                          {ControllerKind::kTangoNoSwitch, "tango-noswitch"},
                                                          {ControllerKind::kTango, "tango"}});
  return k;
}

const EnumNames<GoalSourceKind>& enumNames(GoalSourceKind) {
  // "topological" (the map with localisation, the Navigator's first spelling) reads as no-gt.
  static const EnumNames<GoalSourceKind> k("goal source", {{GoalSourceKind::kGtMetric, "gt-metric"},
                                                           {GoalSourceKind::kGtTopological, "gt-topological"},
                                                           {GoalSourceKind::kTopological, "no-gt"},
                                                           {GoalSourceKind::kTopological, "topological", true}});
  return k;
}

const EnumNames<LocalizationStatus>& enumNames(LocalizationStatus) {
  static const EnumNames<LocalizationStatus> k("localization", {{LocalizationStatus::kLocalized, "localized"},
                                                                {LocalizationStatus::kRelocalized, "relocalized"},
                                                                {LocalizationStatus::kTracked, "tracked"},
                                                                {LocalizationStatus::kLost, "lost"}});
  return k;
}

}  // namespace tango::nav

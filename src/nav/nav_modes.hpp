#pragma once
// The Navigator's modes. Each is an enum with one name table (core/enum_names.hpp) that
// parses configs and CLI options, lists the names in --help and names them in reports.
#include "core/enum_names.hpp"

namespace tango::nav {

// The local controller (paper §III-C): TANGO with the RoboHop fallback when no
// traversable ground is visible, TANGO alone (drives straight without a path), or
// RoboHop segment servoing alone. (Declared in the paper's table order: reports sort by it.)
enum class ControllerKind { kRoboHop, kTangoNoSwitch, kTango };

// Where the per-step goal mask comes from: simulator geodesic distances of the visible
// instances (gt-metric), the map built from simulator instance ids with the view
// associated by id (gt-topological), or the topological map with the view localised by
// the perception back-ends (no-gt: the paper's "No-GT"; "topological" is accepted too).
enum class GoalSourceKind { kGtMetric, kGtTopological, kTopological };

// How a step's view was placed in the map.
enum class LocalizationStatus {
  kLocalized,    // matched in the window around the previous estimate (gt sources: a map object is visible)
  kRelocalized,  // matched after widening the window
  kTracked,      // no map match; the view's segments inherit the previous view's map nodes
  kLost,         // no match (or no segment): the previous estimate is kept
};

const EnumNames<ControllerKind>& enumNames(ControllerKind);
const EnumNames<GoalSourceKind>& enumNames(GoalSourceKind);
const EnumNames<LocalizationStatus>& enumNames(LocalizationStatus);

}  // namespace tango::nav

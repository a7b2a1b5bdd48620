#pragma once
// Recovery from a lost stretch. A robot that cannot place its view in the map (no segment
// matched anywhere searched; the Navigator counts tracked views too) would drive on
// towards the farthest point in view, as the reference implementation does, and often
// away from the teach path: at a 0.4 m camera height a wall or a corner near the goal
// matches nothing. Instead, after `after_steps` lost steps in a row it turns in place, to
// the side it last turned while localised, until a view matches again or it has turned
// `max_turn_rad`; then the controller drives for another `after_steps` steps before it
// turns again. after_steps = 0 is the reference's behaviour. With frame-to-frame tracking
// (whose steps count as lost here), turning after 10 steps gives TANGO 229 successes of the
// 324 no-gt runs of the 108-episode benchmark, against 202 after 5 (docs/results.md).
#include <optional>

#include "core/config_key.hpp"
#include "core/geometry.hpp"

namespace tango::nav {

struct LostRecoveryConfig {
  int after_steps = 10;           // lost steps in a row before turning; 0 = off (the reference)
  double turn_rad = 0.3;          // yaw per step while turning
  double max_turn_rad = 6.283185307179586;  // turning gives up after this much (one full turn)
  void validate(const ConfigKey& key = {}) const;
  template <class V>
  void visit(V&& v) {
    v("after_steps", after_steps, "lost steps in a row before turning in place; 0 = off");
    v("turn_rad", turn_rad, "yaw per step while turning, rad");
    v("max_turn_rad", max_turn_rad, "give up turning after this much yaw, rad");
  }
};

class LostRecovery {
 public:
  explicit LostRecovery(const LostRecoveryConfig& config = {}) : config_(config) {}
  void reset();
  // This step's turn in place, or none (the controller drives). `lost`: this step's
  // localisation found nothing.
  std::optional<Command> step(bool lost);
  // The command the controller gave this step, `lost` as for step(): the turns it gives
  // while localised choose the recovery's side.
  void observe(bool lost, const Command& command);

 private:
  LostRecoveryConfig config_;
  int lost_steps_ = 0;      // in a row, since the last match or the last turn given up
  double turned_rad_ = 0;   // by this turn
  double side_ = 1.0;       // +1 right, -1 left: the last localised turn's side
};

}  // namespace tango::nav

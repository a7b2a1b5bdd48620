#include "nav/lost_recovery.hpp"

#include <cmath>

#include "core/error.hpp"

namespace tango::nav {

void LostRecoveryConfig::validate(const ConfigKey& key) const {
  require(after_steps >= 0 && after_steps <= 100000, "{} = {}: expected in [0, 100000] (0 = off)", key("after_steps"),
          after_steps);
  require(std::isfinite(turn_rad) && turn_rad > 0.0 && turn_rad <= 3.15, "{} = {}: expected in (0, 3.15] rad",
          key("turn_rad"), turn_rad);
  require(std::isfinite(max_turn_rad) && max_turn_rad >= turn_rad && max_turn_rad <= 100.0,
          "{} = {}: expected in [turn_rad = {}, 100] rad", key("max_turn_rad"), max_turn_rad, turn_rad);
}

void LostRecovery::reset() {
  lost_steps_ = 0;
  turned_rad_ = 0;
  side_ = 1.0;
}

std::optional<Command> LostRecovery::step(bool lost) {
  if (!lost || config_.after_steps == 0) {
    lost_steps_ = 0;
    turned_rad_ = 0;
    return std::nullopt;
  }
  if (++lost_steps_ <= config_.after_steps) return std::nullopt;
  turned_rad_ += config_.turn_rad;
  if (turned_rad_ + config_.turn_rad > config_.max_turn_rad + 1e-9) {  // the last step of a turn that matched nothing
    lost_steps_ = 0;
    turned_rad_ = 0;
  }
  return Command{0.0, side_ * config_.turn_rad};
}

void LostRecovery::observe(bool lost, const Command& command) {
  if (!lost && command.yaw_rad != 0.0) side_ = command.yaw_rad > 0.0 ? 1.0 : -1.0;
}

}  // namespace tango::nav

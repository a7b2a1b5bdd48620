#include "control/pid.hpp"

#include <cmath>

#include "core/error.hpp"

namespace tango::control {

double Pid::control(double goal, double actual, double dt) {
  require(std::isfinite(goal) && std::isfinite(actual), "Pid: goal {} actual {}: expected finite values", goal, actual);
  require(std::isfinite(dt) && dt > 0.0, "Pid: dt = {}: expected > 0", dt);
  const double error = goal - actual;
  const double integral = integral_prior_ + error * dt;
  const double derivative = (error - error_prior_) / dt;
  error_prior_ = error;
  integral_prior_ = integral;
  return gains_.kp * error + gains_.ki * integral + gains_.kd * derivative + gains_.bias;
}

void Pid::reset() {
  error_prior_ = 0.0;
  integral_prior_ = 0.0;
}

}  // namespace tango::control

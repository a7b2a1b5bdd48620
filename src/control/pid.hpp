#pragma once
// The reference's PID (docs/reference.md §11.7, pid.py SteerPID): error = goal - actual,
// integral += error * dt, derivative = (error - previous error) / dt,
// control = kp * error + ki * integral + kd * derivative + bias. State lasts an episode.
namespace tango::control {

struct PidGains {
  double kp = 0.25;
  double ki = 0.0;
  double kd = 0.0;
  double bias = 0.0;
};

class Pid {
 public:
  explicit Pid(PidGains gains = {}) : gains_(gains) {}
  // One update; dt > 0 (seconds). tango::Error on a non-finite input or dt <= 0.
  double control(double goal, double actual, double dt);
  void reset();

 private:
  PidGains gains_;
  double error_prior_ = 0.0;
  double integral_prior_ = 0.0;
};

}  // namespace tango::control

#pragma once
// The base's motor controller: wheel-speed set points clamped to the motors' top speed and reached
// with a bounded acceleration, as a Pioneer's controller does. Speeds are in the units the robot's
// software commands (m/s at the NOMINAL radius); the ground speed of a wheel is that times its true
// radius scale.
#include <algorithm>
#include <cmath>

namespace smartobj::sim::world {

class WheelMotors {
 public:
  WheelMotors(double max_speed_mps, double max_accel_mps2) : max_speed_(max_speed_mps), max_accel_(max_accel_mps2) {}

  // Saturation at the motor's limit is the hardware's behaviour, not validation: the command is kept
  // as given (see target_*) and only the motors are limited. Non-finite commands stop the wheels.
  void set_targets(double left_mps, double right_mps) {
    target_left_ = std::isfinite(left_mps) ? left_mps : 0.0;
    target_right_ = std::isfinite(right_mps) ? right_mps : 0.0;
  }

  // Moves each wheel's speed toward its clamped target by at most max_accel * dt.
  void update(double dt_s) {
    left_ = ramp(left_, target_left_, dt_s);
    right_ = ramp(right_, target_right_, dt_s);
  }

  double left_mps() const { return left_; }
  double right_mps() const { return right_; }
  double target_left_mps() const { return target_left_; }
  double target_right_mps() const { return target_right_; }

 private:
  double ramp(double current, double target, double dt_s) const {
    const double goal = std::clamp(target, -max_speed_, max_speed_);
    const double step = max_accel_ * dt_s;
    return current + std::clamp(goal - current, -step, step);
  }

  double max_speed_, max_accel_;
  double target_left_ = 0.0, target_right_ = 0.0;
  double left_ = 0.0, right_ = 0.0;
};

}  // namespace smartobj::sim::world

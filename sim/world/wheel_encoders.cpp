#include "sim/world/wheel_encoders.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace smartobj::sim::world {
namespace {

double require_positive(double v, const char* name) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(std::string("robot.") + name + " is " + std::to_string(v) + ", expected > 0");
  }
  return v;
}

}  // namespace

WheelEncoders::WheelEncoders(const scenario::Robot& robot, core::common::Rng rng)
    : rng_(rng),
      sigma_per_sqrt_m_(robot.odometry_error.wheel_sigma_per_sqrt_m),
      true_left_radius_m_(require_positive(robot.wheel_radius_m, "wheel_radius_m") *
                          require_positive(robot.odometry_error.left_radius_scale, "odometry_error.left_radius_scale")),
      true_right_radius_m_(robot.wheel_radius_m *
                           require_positive(robot.odometry_error.right_radius_scale, "odometry_error.right_radius_scale")),
      nominal_radius_m_(robot.wheel_radius_m),
      nominal_base_m_(require_positive(robot.wheel_base_m, "wheel_base_m")),
      ticks_per_rev_(static_cast<double>(robot.encoder_ticks_per_rev)) {
  if (robot.encoder_ticks_per_rev <= 0) throw std::invalid_argument("robot.encoder_ticks_per_rev must be > 0");
  if (!(sigma_per_sqrt_m_ >= 0.0) || !std::isfinite(sigma_per_sqrt_m_)) {
    throw std::invalid_argument("robot.odometry_error.wheel_sigma_per_sqrt_m must be >= 0");
  }
}

void WheelEncoders::add_travel(double left_m, double right_m) {
  const double nl = rng_.normal();
  const double nr = rng_.normal();
  measured_left_m_ += left_m + sigma_per_sqrt_m_ * std::sqrt(std::abs(left_m)) * nl;
  measured_right_m_ += right_m + sigma_per_sqrt_m_ * std::sqrt(std::abs(right_m)) * nr;
}

std::int64_t WheelEncoders::to_ticks(double travel_m, double true_radius_m) const {
  // A counter increments on each full tick passed: floor, so a wheel rocking around an edge toggles.
  return static_cast<std::int64_t>(std::floor(travel_m / (2.0 * std::numbers::pi * true_radius_m) * ticks_per_rev_));
}

WheelTicks WheelEncoders::ticks() const {
  return {to_ticks(measured_left_m_, true_left_radius_m_), to_ticks(measured_right_m_, true_right_radius_m_)};
}

core::ports::OdometryIncrement WheelEncoders::take_odometry(core::common::Time now) {
  const WheelTicks t = ticks();
  const double metres_per_tick = 2.0 * std::numbers::pi * nominal_radius_m_ / ticks_per_rev_;
  const double dl = static_cast<double>(t.left - last_taken_.left) * metres_per_tick;
  const double dr = static_cast<double>(t.right - last_taken_.right) * metres_per_tick;
  last_taken_ = t;
  return {now, (dl + dr) / 2.0, (dr - dl) / nominal_base_m_};
}

}  // namespace smartobj::sim::world

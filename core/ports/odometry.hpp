#pragma once
// Odometry port: increments integrated from wheel encoders with the robot's *nominal* geometry, so the
// systematic error of a real base (wrong wheel radius or base) is inside them, as on real hardware.
#include <functional>

#include "core/common/time.hpp"

namespace smartobj::core::ports {

struct OdometryIncrement {
  core::common::Time time;          // end of the interval
  double delta_distance_m = 0.0;    // mean wheel travel (left + right) / 2
  double delta_theta_rad = 0.0;     // (right - left) / nominal wheel base
};

class Odometry {
 public:
  virtual ~Odometry() = default;
  virtual void set_handler(std::function<void(const OdometryIncrement&)> handler) = 0;
};

}  // namespace smartobj::core::ports

#pragma once
// Integrates odometry increments into a pose estimate, the way the robot's own software does.
#include "core/common/pose2d.hpp"
#include "core/ports/odometry.hpp"

namespace smartobj::core::robot {

class DeadReckoning {
 public:
  explicit DeadReckoning(common::Pose2D start = {}) : pose_(start) {}

  // Midpoint integration: the chord of an arc of length d turning by dtheta leaves at theta + dtheta/2.
  void apply(const ports::OdometryIncrement& inc) {
    const double heading = pose_.theta + inc.delta_theta_rad / 2;
    pose_.x += inc.delta_distance_m * std::cos(heading);
    pose_.y += inc.delta_distance_m * std::sin(heading);
    pose_.theta = common::wrap_angle(pose_.theta + inc.delta_theta_rad);
    distance_m_ += std::abs(inc.delta_distance_m);
  }
  const common::Pose2D& pose() const { return pose_; }
  double distance_m() const { return distance_m_; }

 private:
  common::Pose2D pose_;
  double distance_m_ = 0.0;
};

}  // namespace smartobj::core::robot

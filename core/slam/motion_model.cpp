#include "core/slam/motion_model.hpp"

#include <cmath>

namespace smartobj::core::slam {

common::Pose2D apply_odometry(const common::Pose2D& pose, double delta_d, double delta_theta) {
  const double phi = pose.theta + 0.5 * delta_theta;
  return {pose.x + delta_d * std::cos(phi), pose.y + delta_d * std::sin(phi),
          common::wrap_angle(pose.theta + delta_theta)};
}

MotionJacobians motion_jacobians(const common::Pose2D& pose, double delta_d, double delta_theta) {
  const double phi = pose.theta + 0.5 * delta_theta;
  const double c = std::cos(phi), s = std::sin(phi);
  MotionJacobians j;
  j.f_x << 1.0, 0.0, -delta_d * s,
           0.0, 1.0, delta_d * c,
           0.0, 0.0, 1.0;
  j.f_u << c, -0.5 * delta_d * s,
           s, 0.5 * delta_d * c,
           0.0, 1.0;
  return j;
}

Eigen::Matrix2d odometry_noise(const MotionNoise& n, double delta_d, double delta_theta) {
  const double ad = std::abs(delta_d), at = std::abs(delta_theta);
  Eigen::Matrix2d q = Eigen::Matrix2d::Zero();
  q(0, 0) = n.d_var_per_m * ad + n.d_var_per_rad * at + n.d_var_floor;
  q(1, 1) = n.theta_var_per_rad * at + n.theta_var_per_m * ad + n.theta_var_floor;
  return q;
}

}  // namespace smartobj::core::slam

#pragma once
// Differential-drive motion model for odometry increments (PAPER.md 3.1, mu^- = f(u, mu)).
// Midpoint integration: the robot turns half the increment, drives, turns the other half. This is exact
// for a constant-curvature arc to second order and is what a 10-50 Hz odometry stream needs.
#include <Eigen/Core>

#include "core/common/pose2d.hpp"
#include "core/ports/odometry.hpp"

#include "core/common/config_fields.hpp"

namespace smartobj::core::slam {

// Odometry noise grows with travelled distance and turned angle (Thrun's alpha model, in variances):
//   var(delta_d)     = d_var_per_m * |d| + d_var_per_rad * |dtheta|
//   var(delta_theta) = theta_var_per_rad * |dtheta| + theta_var_per_m * |d|
// Variances linear in |increment| make the accumulated noise independent of the odometry rate.
struct MotionNoise {
  double d_var_per_m = 0.02 * 0.02;                  // 2 cm / sqrt(m)
  double d_var_per_rad = 0.005 * 0.005;
  double theta_var_per_rad = 0.02 * 0.02;            // ~1.1 deg / sqrt(rad)
  double theta_var_per_m = 0.01 * 0.01;              // ~0.6 deg / sqrt(m): heading drift while driving
  // A floor keeps Q positive definite for zero increments (a stopped robot still jitters in the filter).
  double d_var_floor = 1e-10;
  double theta_var_floor = 1e-10;

  static constexpr const char* kDefinedIn = "core/slam/motion_model.hpp";
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using config::Range;
    v.field(c.d_var_per_m, {"d_var_per_m", "m^2/m", Range::non_negative(), "variance of the travelled distance per metre driven"});
    v.field(c.d_var_per_rad, {"d_var_per_rad", "m^2/rad", Range::non_negative(), "variance of the travelled distance per radian turned"});
    v.field(c.theta_var_per_rad, {"theta_var_per_rad", "rad^2/rad", Range::non_negative(), "variance of the heading change per radian turned"});
    v.field(c.theta_var_per_m, {"theta_var_per_m", "rad^2/m", Range::non_negative(), "variance of the heading change per metre driven"});
    v.field(c.d_var_floor, {"d_var_floor", "m^2", Range::positive(), "least distance variance of an increment (keeps Q positive definite)"});
    v.field(c.theta_var_floor, {"theta_var_floor", "rad^2", Range::positive(), "least heading variance of an increment"});
  }
};

struct MotionJacobians {
  Eigen::Matrix3d f_x;          // d f / d pose
  Eigen::Matrix<double, 3, 2> f_u;  // d f / d (delta_d, delta_theta)
};

common::Pose2D apply_odometry(const common::Pose2D& pose, double delta_d, double delta_theta);
MotionJacobians motion_jacobians(const common::Pose2D& pose, double delta_d, double delta_theta);
// Covariance of (delta_d, delta_theta) for one increment.
Eigen::Matrix2d odometry_noise(const MotionNoise& noise, double delta_d, double delta_theta);

}  // namespace smartobj::core::slam

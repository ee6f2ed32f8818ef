#include "core/slam/odometry_bias.hpp"

#include "core/slam/motion_model.hpp"

namespace smartobj::core::slam {

BiasedMotion biased_motion(const common::Pose2D& pose, double delta_d, double delta_theta, const OdometryBias& bias) {
  const double turn = (1.0 + bias.turn_scale) * delta_theta + bias.curvature_rad_per_m * delta_d;
  const MotionJacobians j = motion_jacobians(pose, delta_d, turn);
  BiasedMotion m;
  m.after = apply_odometry(pose, delta_d, turn);
  m.f_pose = j.f_x;
  // Chain rule through turn(b, s, delta_d, delta_theta); j.f_u's second column is d after / d turn.
  m.f_bias.col(0) = j.f_u.col(1) * delta_d;
  m.f_bias.col(1) = j.f_u.col(1) * delta_theta;
  m.f_noise.col(0) = j.f_u.col(0) + j.f_u.col(1) * bias.curvature_rad_per_m;
  m.f_noise.col(1) = j.f_u.col(1) * (1.0 + bias.turn_scale);
  return m;
}

OdometryBias odometry_bias_of(double left_radius_scale, double right_radius_scale, double wheel_base_scale,
                              double nominal_wheel_base_m) {
  // dtheta_true = (r_r dr - r_l dl) / (B_s B) with dr, dl = d +- B dtheta / 2 (the header's exact form).
  OdometryBias b;
  b.curvature_rad_per_m = (right_radius_scale - left_radius_scale) / (wheel_base_scale * nominal_wheel_base_m);
  b.turn_scale = 0.5 * (right_radius_scale + left_radius_scale) / wheel_base_scale - 1.0;
  return b;
}

}  // namespace smartobj::core::slam

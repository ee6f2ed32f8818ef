#pragma once
// Systematic odometry error, estimated online by the EKF (self-calibration: the bias joins the state).
//
// Why: a differential drive's wheel radii and wheel base are never exactly the nominal ones. With true
// radii (1 + e_l), (1 + e_r) times nominal and a true wheel base (1 + e_B) times the nominal B, the true
// heading change is, exactly,
//   dtheta_true = (1 + s) * dtheta + b * d,   b = (e_r - e_l) / ((1 + e_B) B),   1 + s = (1 + (e_r + e_l) / 2) / (1 + e_B),
// where d and dtheta are the odometry's increments (to first order b = (e_r - e_l) / B, s = (e_r + e_l) / 2 - e_B). b (rad per metre driven) bends every straight leg the
// same way, so its heading error grows with distance and its position error with distance squared: the
// office robot's 0.2 % radius mismatch is b = -0.006 rad/m, 0.4 rad over a 70 m mission, three times
// what its random wheel noise gives. s scales every turn (the 0.5 % wheel-base error). The filter's
// random-walk noise cannot describe either; as states they are observable from the ranges, which fix
// the heading a little at a time, when the route both drives straight (b) and turns (s): on a circle only
// b + s / radius shows.
//
// The distance's own error, d_true = (1 + (e_l + e_r) / 2) d + (e_r - e_l) B dtheta / 4, is left out: its
// scale term is zero for radii that err in opposite directions, and ranges measure it poorly.
#include <Eigen/Core>

#include "core/common/config_fields.hpp"
#include "core/common/pose2d.hpp"

namespace smartobj::core::slam {

// Prior standard deviations of the bias states; 0 leaves that state out of the filter.
struct OdometryBiasPrior {
  double curvature_sigma_rad_per_m = 0.0;  // b
  double turn_scale_sigma = 0.0;           // s
  bool any() const { return curvature_sigma_rad_per_m > 0.0 || turn_scale_sigma > 0.0; }

  static constexpr const char* kDefinedIn = "core/slam/odometry_bias.hpp";
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using config::Range;
    v.field(c.curvature_sigma_rad_per_m, {"curvature_sigma_rad_per_m", "rad/m", Range::between(0, 1), "prior sigma of the heading drift per metre driven; 0: not estimated"});
    v.field(c.turn_scale_sigma, {"turn_scale_sigma", "", Range::between(0, 0.5), "prior sigma of the turn scale error; 0: not estimated"});
  }
};

struct OdometryBias {
  double curvature_rad_per_m = 0.0;
  double turn_scale = 0.0;
};

// One odometry increment applied with a bias, and its Jacobians.
struct BiasedMotion {
  common::Pose2D after;
  Eigen::Matrix3d f_pose;              // d after / d (x, y, theta)
  Eigen::Matrix<double, 3, 2> f_bias;  // d after / d (b, s)
  Eigen::Matrix<double, 3, 2> f_noise; // d after / d (delta_d, delta_theta): where the odometry noise enters
};

// Midpoint integration (motion_model.hpp) of (delta_d, (1 + s) delta_theta + b delta_d). With a zero bias
// it is apply_odometry / motion_jacobians exactly.
BiasedMotion biased_motion(const common::Pose2D& pose, double delta_d, double delta_theta, const OdometryBias& bias);

// The bias a simulated robot's wheels give (the formulas above), for scoring the estimate.
OdometryBias odometry_bias_of(double left_radius_scale, double right_radius_scale, double wheel_base_scale,
                              double nominal_wheel_base_m);

}  // namespace smartobj::core::slam

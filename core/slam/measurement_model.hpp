#pragma once
// The two measurement models of a received packet (PAPER.md 3.1):
//  - range domain: z = d from eq. (1), h = |m - r|, noise sigma_d from the calibration table (the paper);
//  - dB domain:    z = P in dBm,     h = A - 10 n_p log10(|m - r| / d0), noise sigma_dB.
// Why both: log-normal shadowing is Gaussian in dB, so the dB model is the exact likelihood; inverting
// eq. (1) turns it into a skewed range with mean d * exp((sigma_dB ln10 / (10 n_p))^2 / 2), i.e. a bias
// of +11 % at 4 dB and +53 % at 8 dB. The benchmark measures what that costs.
//
// The antenna is at the robot's centre, so h does not depend on theta: H has four non-zeros
// (robot x, y and mote x, y). The EKF exploits exactly that sparsity.
#include <Eigen/Core>

#include "core/ranging/path_loss.hpp"

namespace smartobj::core::slam {

enum class MeasurementDomain { kRange, kDb };

struct MeasurementPrediction {
  double h = 0.0;              // expected measurement
  double distance_m = 0.0;     // |m - r|
  Eigen::Vector2d d_robot;     // d h / d (robot x, y)
  Eigen::Vector2d d_mote;      // d h / d (mote x, y)
  double d_theta = 0.0;        // d h / d (robot heading)
};

// Distances below this are not linearisable (h and its slope blow up); updates there are skipped.
inline constexpr double kMinLinearisableDistanceM = 0.05;

MeasurementPrediction predict_range(const Eigen::Vector2d& robot_xy, const Eigen::Vector2d& mote_xy);
MeasurementPrediction predict_db(const Eigen::Vector2d& robot_xy, const Eigen::Vector2d& mote_xy,
                                 const ranging::PathLossModel& model);
inline MeasurementPrediction predict_measurement(MeasurementDomain domain, const Eigen::Vector2d& robot_xy,
                                                 const Eigen::Vector2d& mote_xy,
                                                 const ranging::PathLossModel& model) {
  return domain == MeasurementDomain::kRange ? predict_range(robot_xy, mote_xy)
                                             : predict_db(robot_xy, mote_xy, model);
}

// A camera's bearing of the mote's object from the robot centre, relative to the heading (positive to the
// left): h = atan2(m - r) - theta, wrapped. The only model here that depends on theta (d_theta = -1).
MeasurementPrediction predict_bearing(const Eigen::Vector2d& robot_xy, double robot_theta,
                                      const Eigen::Vector2d& mote_xy);

// Second-order EKF terms (Gelb 1974): with Hs the Hessian of h w.r.t. delta = m - r and S = cov(delta),
//   E[h] ~ h + tr(Hs S) / 2,   var[h] ~ J S J^T + tr(Hs S Hs S) / 2.
// Why: the robot passes within a metre or two of motes, where both models bend sharply (range: curvature
// 1/d across the line of sight; dB: 1/d^2); a first-order EKF there is overconfident and its NEES shows it.
// range: Hs = (I - u u^T) / d;  dB: Hs = -(10 n_p / ln 10) (I - 2 u u^T) / d^2.
struct SecondOrderTerms {
  double mean = 0.0;      // add to h
  double variance = 0.0;  // add to R
};
SecondOrderTerms second_order_terms(MeasurementDomain domain, const Eigen::Vector2d& delta,
                                    const Eigen::Matrix2d& delta_cov, const ranging::PathLossModel& model);
// The same over (delta, c), c the sensor's two calibration states (sensor_calibration.hpp) correlated with
// delta: the reading's Hessian is [[hessian_dd, u g'^T], [g' u^T, 0]] (u the unit line of sight, g' the
// calibration gradient's slope in the distance: a range's scale multiplies the distance) and the joint
// covariance [[delta_cov, delta_c_cov], [., c_cov]]. Why: a scale state and a far mote's distance are
// estimated together, and their product's linearisation error (sigma_s sigma_d: 0.1 x 4 m at a join) is
// 40x a UWB reading's noise, which a first-order update takes as information it does not have.
SecondOrderTerms second_order_terms(const Eigen::Matrix2d& hessian_dd, const Eigen::Vector2d& u,
                                    const Eigen::Vector2d& gradient_slope, const Eigen::Matrix2d& delta_cov,
                                    const Eigen::Matrix2d& delta_c_cov, const Eigen::Matrix2d& c_cov);
// The Hessian itself (exposed for the numerical-derivative test).
Eigen::Matrix2d measurement_hessian(MeasurementDomain domain, const Eigen::Vector2d& delta,
                                    const ranging::PathLossModel& model);

const char* to_string(MeasurementDomain d);

}  // namespace smartobj::core::slam

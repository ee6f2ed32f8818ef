#include "core/slam/measurement_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/common/pose2d.hpp"

namespace smartobj::core::slam {

MeasurementPrediction predict_range(const Eigen::Vector2d& robot_xy, const Eigen::Vector2d& mote_xy) {
  MeasurementPrediction p;
  const Eigen::Vector2d delta = mote_xy - robot_xy;
  p.distance_m = delta.norm();
  p.h = p.distance_m;
  const double d = std::max(p.distance_m, kMinLinearisableDistanceM);
  p.d_mote = delta / d;
  p.d_robot = -p.d_mote;
  return p;
}

MeasurementPrediction predict_db(const Eigen::Vector2d& robot_xy, const Eigen::Vector2d& mote_xy,
                                 const ranging::PathLossModel& model) {
  MeasurementPrediction p = predict_range(robot_xy, mote_xy);
  const double d = std::max(p.distance_m, kMinLinearisableDistanceM);
  p.h = model.expected_dbm(d);
  const double slope = model.dbm_slope_per_m(d);
  p.d_mote *= slope;
  p.d_robot *= slope;
  return p;
}

MeasurementPrediction predict_bearing(const Eigen::Vector2d& robot_xy, double robot_theta,
                                      const Eigen::Vector2d& mote_xy) {
  MeasurementPrediction p;
  const Eigen::Vector2d delta = mote_xy - robot_xy;
  p.distance_m = delta.norm();
  p.h = common::wrap_angle(std::atan2(delta.y(), delta.x()) - robot_theta);
  const double d = std::max(p.distance_m, kMinLinearisableDistanceM);
  p.d_mote = Eigen::Vector2d(-delta.y(), delta.x()) / (d * d);
  p.d_robot = -p.d_mote;
  p.d_theta = -1.0;
  return p;
}

Eigen::Matrix2d measurement_hessian(MeasurementDomain domain, const Eigen::Vector2d& delta,
                                    const ranging::PathLossModel& model) {
  const double d = std::max(delta.norm(), kMinLinearisableDistanceM);
  const Eigen::Vector2d u = delta / d;
  const Eigen::Matrix2d uu = u * u.transpose();
  if (domain == MeasurementDomain::kRange) return (Eigen::Matrix2d::Identity() - uu) / d;
  const double k = 10.0 * model.n_p / std::numbers::ln10;
  return -k * (Eigen::Matrix2d::Identity() - 2.0 * uu) / (d * d);
}

SecondOrderTerms second_order_terms(MeasurementDomain domain, const Eigen::Vector2d& delta,
                                    const Eigen::Matrix2d& delta_cov, const ranging::PathLossModel& model) {
  const Eigen::Matrix2d hs = measurement_hessian(domain, delta, model) * delta_cov;
  return {0.5 * hs.trace(), 0.5 * (hs * hs).trace()};
}

SecondOrderTerms second_order_terms(const Eigen::Matrix2d& hessian_dd, const Eigen::Vector2d& u,
                                    const Eigen::Vector2d& gradient_slope, const Eigen::Matrix2d& delta_cov,
                                    const Eigen::Matrix2d& delta_c_cov, const Eigen::Matrix2d& c_cov) {
  Eigen::Matrix4d h = Eigen::Matrix4d::Zero(), p;
  h.topLeftCorner<2, 2>() = hessian_dd;
  h.topRightCorner<2, 2>() = u * gradient_slope.transpose();
  h.bottomLeftCorner<2, 2>() = h.topRightCorner<2, 2>().transpose();
  p << delta_cov, delta_c_cov, delta_c_cov.transpose(), c_cov;
  const Eigen::Matrix4d hp = h * p;
  return {0.5 * hp.trace(), 0.5 * (hp * hp).trace()};
}

const char* to_string(MeasurementDomain d) { return d == MeasurementDomain::kRange ? "range" : "db"; }

}  // namespace smartobj::core::slam

#include "sim/scoring/consistency.hpp"

#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Cholesky>

#include "core/common/normal_quantile.hpp"

namespace smartobj::sim::scoring {

double nees(const Eigen::VectorXd& error, const Eigen::MatrixXd& cov) {
  const Eigen::LLT<Eigen::MatrixXd> llt(cov);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return error.dot(llt.solve(error));
}

double pose_nees(const core::common::Pose2D& est, const core::common::Pose2D& truth, const Eigen::Matrix3d& cov) {
  Eigen::VectorXd e(3);
  e << est.x - truth.x, est.y - truth.y, core::common::wrap_angle(est.theta - truth.theta);
  return nees(e, cov);
}

double position_nees(const Eigen::Vector2d& est, const core::common::Point2D& truth, const Eigen::Matrix2d& cov) {
  Eigen::VectorXd e(2);
  e << est.x() - truth.x, est.y() - truth.y;
  return nees(e, cov);
}

double position_error(const Eigen::Vector2d& est, const core::common::Point2D& truth) {
  return std::hypot(est.x() - truth.x, est.y() - truth.y);
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double rms(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

double chi_square_quantile(double dof, double probability) {
  const double z = core::common::normal_quantile(probability);
  const double h = 2.0 / (9.0 * dof);
  const double t = 1.0 - h + z * std::sqrt(h);
  return dof * t * t * t;
}

NeesBand average_nees_band(int dim, int runs, double p) {
  const double dof = static_cast<double>(dim) * runs;
  const double tail = 0.5 * (1.0 - p);
  return {chi_square_quantile(dof, tail) / runs, chi_square_quantile(dof, 1.0 - tail) / runs};
}

}  // namespace smartobj::sim::scoring

#include "sim/scoring/consistency.hpp"

#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Cholesky>

namespace smartobj::sim::scoring {
namespace {

// Acklam's rational approximation of the standard normal quantile (|error| < 1.2e-9).
double normal_quantile(double p) {
  assert(p > 0.0 && p < 1.0);
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01, -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  const double lo = 0.02425;
  if (p < lo) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - lo) return -normal_quantile(1 - p);
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

}  // namespace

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
  const double z = normal_quantile(probability);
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

#include "sim/scoring/crlb.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Dense>

namespace smartobj::sim::scoring {

Eigen::Matrix2d rss_fisher_information(const std::vector<core::common::Point2D>& positions,
                                       const core::common::Point2D& node, double sigma_db, double n_p) {
  const double k = 10.0 * n_p / (sigma_db * std::numbers::ln10);
  const double b = k * k;
  Eigen::Matrix2d f = Eigen::Matrix2d::Zero();
  for (const auto& r : positions) {
    const Eigen::Vector2d d(node.x - r.x, node.y - r.y);
    const double d2 = d.squaredNorm();
    if (d2 < 1e-4) continue;
    // u u^T / d^2 = d d^T / d^4
    f += b * d * d.transpose() / (d2 * d2);
  }
  return f;
}

namespace {
double rms_from_information(const Eigen::Matrix2d& f) {
  const double det = f.determinant();
  if (!(det > 1e-12 * f.squaredNorm()) || !(det > 0.0)) return std::numeric_limits<double>::infinity();
  // trace(F^-1) = trace(F) / det(F) for a 2 x 2 matrix.
  return std::sqrt(f.trace() / det);
}
}  // namespace

double rss_crlb_rms(const std::vector<core::common::Point2D>& positions, const core::common::Point2D& node,
                    double sigma_db, double n_p) {
  return rms_from_information(rss_fisher_information(positions, node, sigma_db, n_p));
}

Eigen::Matrix2d rss_fisher_information_correlated(const std::vector<core::common::Point2D>& positions,
                                                  const core::common::Point2D& node, double sigma_db, double n_p,
                                                  double decorrelation_m) {
  if (decorrelation_m <= 0.0) return rss_fisher_information(positions, node, sigma_db, n_p);
  const double k = 10.0 * n_p / std::numbers::ln10;
  // grad of h = A - 10 n_p log10(|p - r|) w.r.t. the node p: -k (p - r) / |p - r|^2.
  auto gradient = [&](const core::common::Point2D& r) {
    const Eigen::Vector2d d(node.x - r.x, node.y - r.y);
    return Eigen::Vector2d(-k * d / std::max(d.squaredNorm(), 1e-4));
  };
  Eigen::Matrix2d f = Eigen::Matrix2d::Zero();
  for (std::size_t i = 0; i < positions.size(); ++i) {
    Eigen::Vector2d g = gradient(positions[i]) / sigma_db;
    if (i > 0) {
      const double moved = std::hypot(positions[i].x - positions[i - 1].x, positions[i].y - positions[i - 1].y);
      const double rho = std::exp(-moved / decorrelation_m);
      if (rho > 1.0 - 1e-9) continue;
      g = (gradient(positions[i]) - rho * gradient(positions[i - 1])) / (sigma_db * std::sqrt(1.0 - rho * rho));
    }
    f += g * g.transpose();
  }
  return f;
}

double rss_crlb_rms_correlated(const std::vector<core::common::Point2D>& positions, const core::common::Point2D& node,
                               double sigma_db, double n_p, double decorrelation_m) {
  return rms_from_information(rss_fisher_information_correlated(positions, node, sigma_db, n_p, decorrelation_m));
}

}  // namespace smartobj::sim::scoring

#include "sim/scoring/crlb.hpp"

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

double rss_crlb_rms(const std::vector<core::common::Point2D>& positions, const core::common::Point2D& node,
                    double sigma_db, double n_p) {
  const Eigen::Matrix2d f = rss_fisher_information(positions, node, sigma_db, n_p);
  const double det = f.determinant();
  if (!(det > 1e-12 * f.squaredNorm()) || !(det > 0.0)) return std::numeric_limits<double>::infinity();
  // trace(F^-1) = trace(F) / det(F) for a 2 x 2 matrix.
  return std::sqrt(f.trace() / det);
}

}  // namespace smartobj::sim::scoring

#include "core/slam/trilateration.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace smartobj::core::slam {

void TrilaterationInitialiser::add(const Eigen::Vector2d& robot_xy, double range_m, double sigma_m) {
  positions_.push_back(robot_xy);
  ranges_.push_back(range_m);
  sigmas_.push_back(sigma_m);
  const double b = config_.min_baseline_m;
  if (!first_) {
    first_ = robot_xy;
  } else if (!second_) {
    if ((robot_xy - *first_).norm() >= b) second_ = robot_xy;
  } else if (!third_) {
    const Eigen::Vector2d dir = (*second_ - *first_).normalized();
    const Eigen::Vector2d off = robot_xy - *first_;
    if (std::abs(dir.x() * off.y() - dir.y() * off.x()) >= b) third_ = robot_xy;
  }
}

std::optional<TrilaterationResult> TrilaterationInitialiser::solve() const {
  if (!ready()) return std::nullopt;
  return solve_ranges(positions_, ranges_, sigmas_, config_.gauss_newton_iterations);
}

std::optional<TrilaterationResult> solve_ranges(const std::vector<Eigen::Vector2d>& positions,
                                                const std::vector<double>& ranges,
                                                const std::vector<double>& sigmas, int iterations) {
  const auto n = static_cast<Eigen::Index>(positions.size());
  if (n < 3) return std::nullopt;
  // Linear start: subtracting the mean circle equation removes |m|^2:
  //   2 (p_i - p_bar)^T m = |p_i|^2 - mean|p|^2 - (r_i^2 - mean r^2).
  Eigen::Vector2d p_bar = Eigen::Vector2d::Zero();
  double sq_bar = 0.0, r2_bar = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    p_bar += positions[i];
    sq_bar += positions[i].squaredNorm();
    r2_bar += ranges[i] * ranges[i];
  }
  p_bar /= static_cast<double>(n);
  sq_bar /= static_cast<double>(n);
  r2_bar /= static_cast<double>(n);
  Eigen::MatrixXd a(n, 2);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a.row(i) = 2.0 * (positions[i] - p_bar).transpose();
    b(i) = positions[i].squaredNorm() - sq_bar - (ranges[i] * ranges[i] - r2_bar);
  }
  const Eigen::Matrix2d ata = a.transpose() * a;
  if (std::abs(ata.determinant()) < 1e-9) return std::nullopt;
  Eigen::Vector2d m = ata.ldlt().solve(a.transpose() * b);

  Eigen::Matrix2d info = Eigen::Matrix2d::Zero();
  for (int it = 0; it <= iterations; ++it) {
    info.setZero();
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector2d d = m - positions[i];
      const double rho = std::max(d.norm(), 1e-3);
      const Eigen::Vector2d j = d / rho;
      const double w = 1.0 / (sigmas[i] * sigmas[i]);
      info += w * j * j.transpose();
      g += w * j * (ranges[i] - rho);
    }
    if (it == iterations || std::abs(info.determinant()) < 1e-12) break;
    const Eigen::Vector2d step = info.ldlt().solve(g);
    m += step;
    if (step.norm() < 1e-6) {
      iterations = it + 1;  // one more pass to evaluate the information at the solution
    }
  }
  if (!m.allFinite() || std::abs(info.determinant()) < 1e-12) return std::nullopt;
  return TrilaterationResult{m, info.inverse()};
}

}  // namespace smartobj::core::slam

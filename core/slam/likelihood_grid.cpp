#include "core/slam/likelihood_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/slam/exp_or_zero.hpp"

namespace smartobj::core::slam {

LikelihoodGrid::LikelihoodGrid(const EnvironmentBounds& bounds, int max_cells, double min_cell_m) : bounds_(bounds) {
  const double side = std::max(min_cell_m, std::sqrt(bounds.area() / std::max(1, max_cells)));
  nx_ = std::max(1, static_cast<int>(std::ceil(bounds.width() / side)));
  ny_ = std::max(1, static_cast<int>(std::ceil(bounds.height() / side)));
  cell_x_ = bounds.width() / nx_;
  cell_y_ = bounds.height() / ny_;
  log_likelihood_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0.0);
  centre_x_.resize(log_likelihood_.size());
  centre_y_.resize(log_likelihood_.size());
  for_each_cell([&](std::size_t k, double x, double y) {
    centre_x_[k] = x;
    centre_y_[k] = y;
  });
  any_free_ = any_free_centre();
}

bool LikelihoodGrid::any_free_centre() const {
  bool any = false;
  for_each_cell([&](std::size_t, double x, double y) { any = any || bounds_.contains(x, y); });
  return any;
}

double LikelihoodGrid::best_posterior_cell() const {
  double best = -std::numeric_limits<double>::infinity();
  for_each_posterior_cell([&](std::size_t k, double, double) { best = std::max(best, log_likelihood_[k]); });
  return best;
}

double LikelihoodGrid::log_mean_likelihood() const {
  const double best = best_posterior_cell();
  if (!std::isfinite(best)) return 0.0;  // no evidence anywhere: every place as likely
  double sum = 0.0;
  std::size_t n = 0;
  for_each_posterior_cell([&](std::size_t k, double, double) {
    sum += exp_or_zero(log_likelihood_[k] - best);
    ++n;
  });
  return best + std::log(sum / static_cast<double>(n));
}

LikelihoodGrid::Mode LikelihoodGrid::posterior_mode(double radius) const {
  Mode m;
  // The best cell (the first in storage order on a tie) and its value, in one pass.
  double best = -std::numeric_limits<double>::infinity();
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  for_each_posterior_cell([&](std::size_t k, double x, double y) {
    if (log_likelihood_[k] > best) {
      best = log_likelihood_[k];
      at = {x, y};
    }
  });
  if (!std::isfinite(best)) return m;  // no cell any place can be weighed by
  double total = 0.0, inside = 0.0;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Matrix2d sq = Eigen::Matrix2d::Zero();
  const double cell_var_x = cell_x_ * cell_x_ / 12.0, cell_var_y = cell_y_ * cell_y_ / 12.0;
  for_each_posterior_cell([&](std::size_t k, double x, double y) {
    const double w = exp_or_zero(log_likelihood_[k] - best);
    total += w;
    const Eigen::Vector2d c(x, y);
    if ((c - at).squaredNorm() > radius * radius) return;
    inside += w;
    sum += w * c;
    sq += w * c * c.transpose();
  });
  m.mean = sum / inside;
  m.cov = sq / inside - m.mean * m.mean.transpose();
  m.cov(0, 0) += cell_var_x;  // a cell is an area, not a point
  m.cov(1, 1) += cell_var_y;
  m.mass = inside / total;
  return m;
}

std::vector<Eigen::Vector2d> LikelihoodGrid::sample(std::size_t n, common::Rng& rng) const {
  std::vector<Eigen::Vector2d> out;
  if (n == 0) return out;
  out.reserve(n);
  // The posterior's cells and their unnormalised weights.
  std::vector<std::size_t> cells;
  std::vector<double> weights;
  const double best = best_posterior_cell();
  double total = 0.0;
  for_each_posterior_cell([&](std::size_t k, double, double) {
    cells.push_back(k);
    weights.push_back(std::isfinite(best) ? exp_or_zero(log_likelihood_[k] - best) : 1.0);
    total += weights.back();
  });
  const double step = total / static_cast<double>(n);
  double u = rng.uniform() * step, cum = weights[0];
  std::size_t c = 0;
  for (std::size_t i = 0; i < n; ++i, u += step) {
    while (u > cum && c + 1 < cells.size()) cum += weights[++c];
    const double x0 = bounds_.min_x + static_cast<double>(cells[c] % static_cast<std::size_t>(nx_)) * cell_x_;
    const double y0 = bounds_.min_y + static_cast<double>(cells[c] / static_cast<std::size_t>(nx_)) * cell_y_;
    Eigen::Vector2d p;
    for (int tries = 0; tries < 8; ++tries) {
      p = {x0 + rng.uniform() * cell_x_, y0 + rng.uniform() * cell_y_};
      if (bounds_.contains(p.x(), p.y())) break;
    }
    out.push_back(p);
  }
  return out;
}

LikelihoodGrid::Split LikelihoodGrid::best_split(const Eigen::Vector2d& point, double radius) const {
  Split s{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  const double r2 = radius * radius;
  for_each_cell([&](std::size_t k, double x, double y) {
    const double dx = x - point.x(), dy = y - point.y();
    // A place where the mote is known not to be is no rival (every cell centre is in the box).
    if (!bounds_.excluded.empty() && !bounds_.contains(point.x() + dx, point.y() + dy)) return;
    double& best = dx * dx + dy * dy <= r2 ? s.inside : s.outside;
    best = std::max(best, log_likelihood_[k]);
  });
  return s;
}

}  // namespace smartobj::core::slam

#include "core/slam/likelihood_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace smartobj::core::slam {

LikelihoodGrid::LikelihoodGrid(const EnvironmentBounds& bounds, int max_cells, double min_cell_m) : bounds_(bounds) {
  const double side = std::max(min_cell_m, std::sqrt(bounds.area() / std::max(1, max_cells)));
  nx_ = std::max(1, static_cast<int>(std::ceil(bounds.width() / side)));
  ny_ = std::max(1, static_cast<int>(std::ceil(bounds.height() / side)));
  cell_x_ = bounds.width() / nx_;
  cell_y_ = bounds.height() / ny_;
  log_likelihood_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0.0);
}

void LikelihoodGrid::add(const std::function<double(double, double)>& log_likelihood) {
  std::size_t k = 0;
  for (int j = 0; j < ny_; ++j) {
    const double y = bounds_.min_y + (j + 0.5) * cell_y_;
    for (int i = 0; i < nx_; ++i) log_likelihood_[k++] += log_likelihood(bounds_.min_x + (i + 0.5) * cell_x_, y);
  }
}

void LikelihoodGrid::add(const std::function<double(double, double, double&)>& log_likelihood) {
  state_.resize(log_likelihood_.size(), 0.0);
  std::size_t k = 0;
  for (int j = 0; j < ny_; ++j) {
    const double y = bounds_.min_y + (j + 0.5) * cell_y_;
    for (int i = 0; i < nx_; ++i, ++k) log_likelihood_[k] += log_likelihood(bounds_.min_x + (i + 0.5) * cell_x_, y, state_[k]);
  }
}

LikelihoodGrid::Split LikelihoodGrid::best_split(const Eigen::Vector2d& point, double radius) const {
  Split s{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  const double r2 = radius * radius;
  std::size_t k = 0;
  for (int j = 0; j < ny_; ++j) {
    const double dy = bounds_.min_y + (j + 0.5) * cell_y_ - point.y();
    for (int i = 0; i < nx_; ++i, ++k) {
      const double dx = bounds_.min_x + (i + 0.5) * cell_x_ - point.x();
      // A place where the mote is known not to be is no rival (every cell centre is in the box).
      if (!bounds_.excluded.empty() && !bounds_.contains(point.x() + dx, point.y() + dy)) continue;
      double& best = dx * dx + dy * dy <= r2 ? s.inside : s.outside;
      best = std::max(best, log_likelihood_[k]);
    }
  }
  return s;
}

}  // namespace smartobj::core::slam

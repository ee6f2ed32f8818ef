#include "core/ranging/wall_loss_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace smartobj::core::ranging {
namespace {

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

// Proper crossing of segments p + t r and q + s w, 0 < t, s < 1 (strictly: touching is not crossing).
bool crosses(const Eigen::Vector2d& p, const Eigen::Vector2d& r, const Eigen::Vector2d& q, const Eigen::Vector2d& w) {
  const double denom = cross(r, w);
  if (denom == 0.0) return false;  // parallel or collinear: runs along the wall, not through it
  const Eigen::Vector2d qp = q - p;
  const double t = cross(qp, w) / denom;
  const double s = cross(qp, r) / denom;
  return t > 0.0 && t < 1.0 && s > 0.0 && s < 1.0;
}

}  // namespace

WallLossModel::WallLossModel(std::vector<AttenuatingWall> walls) : walls_(std::move(walls)) {
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    const auto& w = walls_[i];
    if (!w.a.allFinite() || !w.b.allFinite() || (w.b - w.a).squaredNorm() == 0.0)
      throw std::invalid_argument("wall loss model: wall " + std::to_string(i) + " has zero length or a non-finite end");
    if (!std::isfinite(w.loss_db) || w.loss_db < 0.0)
      throw std::invalid_argument("wall loss model: wall " + std::to_string(i) + " has loss " +
                                  std::to_string(w.loss_db) + " dB (expected a finite value >= 0)");
  }
}

double WallLossModel::loss_db(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
  double loss = 0.0;
  const Eigen::Vector2d r = to - from;
  for (const auto& w : walls_)
    if (crosses(from, r, w.a, w.b - w.a)) loss += w.loss_db;
  return loss;
}

}  // namespace smartobj::core::ranging

// RingParticleFilter's estimate (ring_particle_filter.hpp): the cloud's dominant cluster by a mean shift,
// the grid's posterior mode, the rival test against the likelihood grid, and the spread of the robot
// positions that the convergence test asks for.
#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "core/slam/ring_particle_filter.hpp"

namespace smartobj::core::slam {
namespace {

double largest_eigenvalue(const Eigen::Matrix2d& c) {
  const double tr = c(0, 0) + c(1, 1);
  const double det = c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0);
  return 0.5 * tr + std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
}

}  // namespace

ClusterEstimate RingParticleFilter::cluster_from(Eigen::Vector2d mean) const {
  // A few mean-shift steps with a flat kernel of radius cluster_radius_m.
  const auto n = shown_.size();
  const double r2 = config_.cluster_radius_m * config_.cluster_radius_m;
  for (int it = 0; it < 6; ++it) {
    Eigen::Vector2d acc = Eigen::Vector2d::Zero();
    double mass = 0.0;
    for (const auto& p : shown_) {
      if ((Eigen::Vector2d(p.x, p.y) - mean).squaredNorm() > r2) continue;
      acc += p.weight * Eigen::Vector2d(p.x, p.y);
      mass += p.weight;
    }
    if (mass <= 0.0) break;
    const Eigen::Vector2d shifted = acc / mass;
    if (shifted == mean) break;  // a fixed point: the remaining steps would not move it
    mean = shifted;
  }
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  double in_mass = 0.0;
  double s_mean = 0.0;  // tracked: the cluster's shadowing mean
  for (std::size_t i = 0; i < n; ++i) {
    const Particle& p = shown_[i];
    const Eigen::Vector2d d = Eigen::Vector2d(p.x, p.y) - mean;
    if (d.squaredNorm() > r2) continue;
    cov += p.weight * d * d.transpose();
    in_mass += p.weight;
    if (tracked()) s_mean += p.weight * shadow_[i];
  }
  if (in_mass > 0.0) cov /= in_mass;
  ClusterEstimate e;
  if (tracked() && in_mass > 0.0) {
    s_mean /= in_mass;
    double s_var = 0.0;
    Eigen::Vector2d cross = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d d = Eigen::Vector2d(xs_[i], ys_[i]) - mean;
      if (d.squaredNorm() > r2) continue;
      const double ds = shadow_[i] - s_mean;
      s_var += shown_[i].weight * ds * ds;
      cross += shown_[i].weight * ds * d;
    }
    // Each particle's own shadowing is uncertain by the shared variance, on top of the spread of the means.
    e.shadowing_mean = s_mean;
    e.shadowing_var = shadow_var_.variance() + s_var / in_mass;
    e.shadowing_cross = cross / in_mass;
  }
  e.mean = mean;
  e.cov = cov;
  e.mass = in_mass;
  e.spread_m = std::sqrt(largest_eigenvalue(cov));
  return e;
}

ClusterEstimate RingParticleFilter::posterior_mode() const {
  const LikelihoodGrid::Mode m = grid_.posterior_mode(config_.cluster_radius_m);
  if (!(m.mass > 0.0)) return estimate_;  // a grid that weighs no place: the cloud's is all there is
  ClusterEstimate e;
  e.mean = m.mean;
  e.cov = m.cov;
  e.mass = m.mass;
  e.spread_m = std::sqrt(largest_eigenvalue(m.cov));
  return e;
}

double RingParticleFilter::rival_margin() const { return rival_margin_at(estimate_.mean); }

double RingParticleFilter::rival_margin_at(const Eigen::Vector2d& point) const {
  const LikelihoodGrid::Split s = grid_.best_split(point, config_.ambiguity_radius_m);
  return s.outside - s.inside;
}

double RingParticleFilter::lateral_spread_m() const {
  if (updates_ < 2) return 0.0;
  const double k = static_cast<double>(updates_);
  const Eigen::Vector2d mean = pos_sum_ / k;
  const Eigen::Matrix2d c = pos_sq_sum_ / k - mean * mean.transpose();
  const double tr = c.trace(), det = c.determinant();
  return std::sqrt(std::max(0.0, 0.5 * tr - std::sqrt(std::max(0.0, 0.25 * tr * tr - det))));
}

}  // namespace smartobj::core::slam

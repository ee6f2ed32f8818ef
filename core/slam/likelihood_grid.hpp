#pragma once
// The log-likelihood of all of a mote's packets so far, on a coarse grid over the whole environment: the
// particle filter's check that its cluster is the only place the data allow, and the weight of the
// particles it re-injects uniformly (ring_particle_filter.hpp).
//
// Why the particles cannot tell: a mode they never sampled, or lost in a resampling, is invisible to
// them, and a cloud sitting on one of two equally likely modes looks exactly like a converged one
// (measured in the co-simulated office at 4 dB, 100 seeds: of the 27 motes that joined the EKF and ended
// more than 3 m off, 17 had joined on a mode whose log-likelihood, over the packets so far, was within 3
// of the true position's). A grid of a couple of thousand cells costs about what the particles cost per
// packet and misses nothing wider than a cell.
#include <algorithm>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "core/common/rng.hpp"
#include "core/slam/environment_bounds.hpp"

namespace smartobj::core::slam {

class LikelihoodGrid {
 public:
  // Square cells of side max(min_cell_m, sqrt(area / max_cells)), covering the bounds.
  LikelihoodGrid(const EnvironmentBounds& bounds, int max_cells, double min_cell_m = 0.2);

  // Adds a log-likelihood at every cell centre: either all cells in one call (PacketLikelihood's arrays),
  // f(xs, ys, n, out) writing the log-likelihoods at the n centres (xs[k], ys[k]) into out, or one cell at a
  // time, f(x, y) returning it.
  template <class F>
  void add(F&& f) {
    scratch_.resize(log_likelihood_.size());
    if constexpr (std::is_invocable_r_v<double, F&, double, double>) {
      for (std::size_t k = 0; k < scratch_.size(); ++k) scratch_[k] = f(centre_x_[k], centre_y_[k]);
    } else {
      f(centre_x_.data(), centre_y_.data(), centre_x_.size(), scratch_.data());
    }
    for (std::size_t k = 0; k < scratch_.size(); ++k) log_likelihood_[k] += scratch_[k];
  }
  // The same for a likelihood with a state per cell (tracked shadowing, correlated_shadowing.hpp), 0 before
  // the first call, to read and update: f(xs, ys, n, state, out), or f(x, y, state) one cell at a time.
  template <class F>
  void add_with_state(F&& f) {
    state_.resize(log_likelihood_.size(), 0.0);
    scratch_.resize(log_likelihood_.size());
    if constexpr (std::is_invocable_r_v<double, F&, double, double, double&>) {
      for (std::size_t k = 0; k < scratch_.size(); ++k) scratch_[k] = f(centre_x_[k], centre_y_[k], state_[k]);
    } else {
      f(centre_x_.data(), centre_y_.data(), centre_x_.size(), state_.data(), scratch_.data());
    }
    for (std::size_t k = 0; k < scratch_.size(); ++k) log_likelihood_[k] += scratch_[k];
  }

  struct Split {
    double inside;   // best cell whose centre is within `radius` of the point (-inf if none)
    double outside;  // best of the others (-inf if none)
  };
  // Cells whose centre lies in an excluded disc of the bounds take part in neither.
  Split best_split(const Eigen::Vector2d& point, double radius) const;
  void exclude(const ExcludedDisc& disc) {
    bounds_.excluded.push_back(disc);
    any_free_ = any_free_centre();
  }

  // The cell containing (x, y) (clamped to the box): its log-likelihood, and its state (0 if stateless).
  double log_likelihood_at(double x, double y) const { return log_likelihood_[cell_index(x, y)]; }
  double state_at(double x, double y) const { return state_.empty() ? 0.0 : state_[cell_index(x, y)]; }
  // log of the mean likelihood over the cells outside the excluded discs, log E_prior[L] under a uniform
  // prior: the normaliser that makes a uniform draw's importance weight L(x) / Z (ring_particle_filter.hpp).
  double log_mean_likelihood() const;
  // n places drawn from the grid's posterior under a uniform prior: a cell with probability L / sum L over the
  // cells outside the excluded discs, then uniformly within it (a draw landing in a disc is drawn again in its
  // cell, a few times). Systematic over the cells, so each cell gets within one of n times its probability.
  // Why: a filter started again from all of a mote's packets (RingParticleFilter::restart) has its whole
  // posterior here, where a ring around the robot would start it from one packet.
  std::vector<Eigen::Vector2d> sample(std::size_t n, common::Rng& rng) const;

  // The posterior's mode region: the weighted mean and covariance (under a uniform prior, over the cells the
  // posterior is over) of the cells whose centre lies within `radius` of the best cell's. Mass 0 (and the
  // rest zero) when no cell's log-likelihood is finite.
  struct Mode {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    double mass = 0.0;  // its share of the posterior
  };
  Mode posterior_mode(double radius) const;

  int cells() const { return nx_ * ny_; }
  double cell_m() const { return cell_x_; }

 private:
  EnvironmentBounds bounds_;
  bool any_free_ = true;  // some cell centre lies outside the excluded discs (kept by the constructor and exclude)
  int nx_ = 1, ny_ = 1;
  double cell_x_ = 1.0, cell_y_ = 1.0;
  std::vector<double> log_likelihood_;  // row-major, y outer
  std::vector<double> state_;           // the same layout; sized by the first stateful add
  std::vector<double> centre_x_, centre_y_;  // the cells' centres, the same layout
  std::vector<double> scratch_;             // one add's log-likelihoods
  std::size_t cell_index(double x, double y) const {
    const int i = std::clamp(static_cast<int>((x - bounds_.min_x) / cell_x_), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>((y - bounds_.min_y) / cell_y_), 0, ny_ - 1);
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i);
  }
  // Calls f(k, x, y) for every cell the posterior is over: the cells outside the excluded discs, or all of them
  // if the discs cover every centre (RangeOnlySlam keeps a tenth of the environment free, but a coarse grid may
  // not see it). Storage order.
  template <class F>
  void for_each_posterior_cell(F&& f) const {
    for_each_cell([&](std::size_t k, double x, double y) {
      if (!any_free_ || bounds_.contains(x, y)) f(k, x, y);
    });
  }
  bool any_free_centre() const;
  // The largest log-likelihood over those cells (-inf if there is none finite).
  double best_posterior_cell() const;
  // Calls f(k, x, y) for every cell k with centre (x, y), in storage order.
  template <class F>
  void for_each_cell(F&& f) const {
    std::size_t k = 0;
    for (int j = 0; j < ny_; ++j) {
      const double y = bounds_.min_y + (j + 0.5) * cell_y_;
      for (int i = 0; i < nx_; ++i, ++k) f(k, bounds_.min_x + (i + 0.5) * cell_x_, y);
    }
  }
};

}  // namespace smartobj::core::slam

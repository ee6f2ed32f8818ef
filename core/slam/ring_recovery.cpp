// RingParticleFilter's recoveries (ring_particle_filter.hpp): particles re-drawn uniformly and weighted
// against all the packets so far, exclusions of places the mote is not, and a restart from the likelihood
// grid's posterior.
#include <cmath>
#include <limits>
#include <vector>

#include "core/slam/ring_particle_filter.hpp"

namespace smartobj::core::slam {

void RingParticleFilter::draw_uniform(Particle& p, common::Rng& rng) const {
  // Uniform over the box minus its excluded discs, by rejection; without discs the first draw is kept, so the
  // random streams are those of a plain box. A draw that never leaves the discs gets zero weight (the callers
  // test contains()).
  for (int tries = 0; tries < 64; ++tries) {
    p.x = rng.uniform(bounds_.min_x, bounds_.max_x);
    p.y = rng.uniform(bounds_.min_y, bounds_.max_y);
    if (bounds_.contains(p.x, p.y)) return;
  }
}

void RingParticleFilter::redraw_uniform(std::size_t i, double log_z, common::Rng& rng) {
  Particle p;
  draw_uniform(p, rng);
  xs_[i] = p.x;
  ys_[i] = p.y;
  // A uniform draw is a sample of the prior; as a sample of the posterior its importance weight is
  // L(x) / Z, Z = E_prior[L], relative to an average particle's 1 / N.
  if (tracked()) shadow_[i] = grid_.state_at(p.x, p.y);
  logw_[i] = bounds_.contains(p.x, p.y)
                 ? grid_.log_likelihood_at(p.x, p.y) - log_z - std::log(static_cast<double>(xs_.size()))
                 : -std::numeric_limits<double>::infinity();
}

void RingParticleFilter::exclude(const ExcludedDisc& disc, common::Rng& rng) {
  bounds_.excluded.push_back(disc);
  free_area_ = std::max(bounds_.free_area(), 1e-6 * bounds_.area());
  grid_.exclude(disc);
  if (xs_.empty()) return;  // not seeded yet: the first ring will respect the disc
  const double log_z = grid_.log_mean_likelihood();
  for (std::size_t i = 0; i < xs_.size(); ++i)
    if (disc.contains(xs_[i], ys_[i])) redraw_uniform(i, log_z, rng);
  normalise_and_estimate();
  if (last_ess_ < config_.resample_ess_fraction * static_cast<double>(xs_.size())) resample_and_roughen(rng);
}

void RingParticleFilter::restart(common::Rng& rng) {
  const auto n = static_cast<std::size_t>(config_.particles);
  const std::vector<Eigen::Vector2d> places = grid_.sample(n, rng);
  xs_.assign(n, 0.0);
  ys_.assign(n, 0.0);
  shadow_.assign(n, 0.0);
  // Samples of the (gridded) posterior: equal weights; a place the discs still hold has none.
  logw_.assign(n, -std::log(static_cast<double>(n)));
  for (std::size_t i = 0; i < n; ++i) {
    xs_[i] = places[i].x();
    ys_[i] = places[i].y();
    if (tracked()) shadow_[i] = grid_.state_at(xs_[i], ys_[i]);
    if (!bounds_.contains(xs_[i], ys_[i])) logw_[i] = -std::numeric_limits<double>::infinity();
  }
  normalise_and_estimate();
}

}  // namespace smartobj::core::slam

#include "core/slam/ring_particle_filter.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include <Eigen/Cholesky>

#include "core/slam/exp_or_zero.hpp"

namespace smartobj::core::slam {
namespace {

constexpr double kMinRhoM = PacketLikelihood::kMinRhoM;

}  // namespace

RingParticleFilter::RingParticleFilter(const RingParticleFilterConfig& config, const EnvironmentBounds& bounds,
                                       MeasurementDomain domain, const ranging::PathLossModel& model,
                                       const ranging::CalibrationTable& table, double sigma_db,
                                       ranging::WallLossModel walls)
    : config_(config),
      bounds_(bounds),
      free_area_(std::max(bounds.free_area(), 1e-6 * bounds.area())),
      domain_(domain),
      model_(model),
      table_(table),
      sigma_db_(sigma_db),
      walls_(std::move(walls)),
      grid_(bounds, config.ambiguity_grid_cells),
      shadow_var_(sigma_db, config.independent_noise_db) {
  assert(config_.particles > 0 && bounds_.area() > 0.0);
  const double diag = std::hypot(bounds_.width(), bounds_.height());
  // Floor density: an outlier is uniform over the measurement's plausible span in the environment.
  const double span = domain_ == MeasurementDomain::kRange
                          ? diag
                          : model_.expected_dbm(kMinRhoM) - model_.expected_dbm(std::max(diag, 2 * kMinRhoM));
  floor_density_ = std::exp(std::log(config_.outlier_probability / span));  // as exp(log) was, to the bit
}

RingParticleFilter::Sigma RingParticleFilter::measurement(const RingMeasurement& m) const {
  if (domain_ == MeasurementDomain::kRange) {
    const double r = config_.ranges_measured ? m.range_m : model_.range_from_dbm(m.rssi_dbm);
    const double s = table_.sigma_at(r);
    return {r, s * s * m.noise_variance_scale};
  }
  return {m.rssi_dbm, sigma_db_ * sigma_db_ * m.noise_variance_scale};
}

double RingParticleFilter::dz_drho(double rho) const {
  return domain_ == MeasurementDomain::kRange ? 1.0 : model_.dbm_slope_per_m(rho);
}

double RingParticleFilter::expected_z(double rho) const {
  return domain_ == MeasurementDomain::kRange ? rho : model_.expected_dbm(rho);
}

PacketLikelihood RingParticleFilter::likelihood(const Sigma& s, const RingMeasurement& m) const {
  LikelihoodModel model;
  model.domain = domain_;
  model.path_loss = &model_;
  model.table = &table_;
  model.walls = &walls_;
  model.outlier_probability = config_.outlier_probability;
  model.floor_density = floor_density_;
  PacketTerms p;
  p.robot_xy = m.robot_xy;
  p.robot_xy_cov = m.robot_xy_cov;
  p.z = s.z;
  p.var_z = s.var_z;
  p.rssi_dbm = m.rssi_dbm;
  p.noise_variance_scale = m.noise_variance_scale;
  return PacketLikelihood(model, p);
}

void RingParticleFilter::particle_log_likelihoods(const PacketLikelihood& l, std::vector<double>& out) {
  out.resize(xs_.size());
  if (!tracked()) {
    l.log_likelihoods(xs_.data(), ys_.data(), xs_.size(), out.data());
    return;
  }
  // A particle outside the environment is not weighed (its weight is zero), so its shadowing mean stays.
  std::vector<std::pair<std::size_t, double>> outside;
  for (std::size_t i = 0; i < xs_.size(); ++i)
    if (!bounds_.contains(xs_[i], ys_[i])) outside.emplace_back(i, shadow_[i]);
  l.tracked_log_likelihoods(xs_.data(), ys_.data(), xs_.size(), shadow_var_, shadow_.data(), out.data());
  for (const auto& [i, mu] : outside) shadow_[i] = mu;
}

void RingParticleFilter::seed(const RingMeasurement& m, common::Rng& rng) {
  const auto n = static_cast<std::size_t>(config_.particles);
  xs_.assign(n, 0.0);
  ys_.assign(n, 0.0);
  logw_.assign(n, 0.0);
  shadow_.assign(n, 0.0);
  shadow_var_.reset();
  const Sigma s = measurement(m);
  const double r0 = std::max(domain_ == MeasurementDomain::kRange ? s.z : model_.range_from_dbm(s.z), kMinRhoM);
  // Proposal: annulus around the robot, Gaussian in the measurement domain, widened isotropically by the
  // robot's position uncertainty; the importance weights below correct for any mismatch.
  const double slope0 = dz_drho(r0);
  const double sample_sigma = std::sqrt(s.var_z + slope0 * slope0 * 0.5 * m.robot_xy_cov.trace());
  const auto ring_count = static_cast<std::size_t>(std::llround((1.0 - config_.uniform_fraction) * static_cast<double>(n)));
  const double ring_share = static_cast<double>(ring_count) / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    Particle p;
    if (i < ring_count) {
      double rho = -1.0;
      for (int tries = 0; tries < 16 && !(rho >= kMinRhoM); ++tries) {
        const double z = rng.normal(s.z, sample_sigma);
        rho = domain_ == MeasurementDomain::kRange ? z : model_.range_from_dbm(z);
      }
      rho = std::max(rho, kMinRhoM);
      const double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
      p.x = m.robot_xy.x() + rho * std::cos(a);
      p.y = m.robot_xy.y() + rho * std::sin(a);
    } else {
      draw_uniform(p, rng);
    }
    xs_[i] = p.x;
    ys_[i] = p.y;
  }
  particle_log_likelihoods(likelihood(s, m), packet_log_likelihoods_);
  for (std::size_t i = 0; i < n; ++i) {
    if (!bounds_.contains(xs_[i], ys_[i])) {
      logw_[i] = -std::numeric_limits<double>::infinity();
      continue;
    }
    const double rho = std::max(std::hypot(xs_[i] - m.robot_xy.x(), ys_[i] - m.robot_xy.y()), kMinRhoM);
    const double e = (s.z - expected_z(rho)) / sample_sigma;
    const double q_ring = exp_or_zero(-0.5 * e * e) / (std::sqrt(2.0 * std::numbers::pi) * sample_sigma) *
                          std::abs(dz_drho(rho)) / (2.0 * std::numbers::pi * rho);
    const double q = ring_share * q_ring + (1.0 - ring_share) / free_area_;
    logw_[i] = packet_log_likelihoods_[i] - std::log(q);
  }
}

void RingParticleFilter::update(const RingMeasurement& m, common::Rng& rng) {
  const Sigma s = measurement(m);
  const bool first = xs_.empty();
  if (first) {
    seed(m, rng);
  } else {
    const auto n = xs_.size();
    // Per unit of information, not per packet: a packet whose variance is k times larger (correlated
    // shadowing) re-injects k times fewer particles, else weak packets would replace the cloud faster than
    // they can sharpen it. The fractional part is drawn, so the expected count is exact.
    const double want = config_.uniform_fraction * static_cast<double>(n) / m.noise_variance_scale;
    auto inject = static_cast<std::size_t>(want);
    const double fraction = want - static_cast<double>(inject);
    if (fraction > 0.0 && rng.uniform() < fraction) ++inject;  // no draw when exact: streams unchanged
    const double log_z = inject > 0 ? grid_.log_mean_likelihood() : 0.0;
    for (std::size_t k = 0; k < inject; ++k) redraw_uniform(static_cast<std::size_t>(rng.uniform_int(n)), log_z, rng);
    if (tracked()) {
      shadow_var_.predict(m.shadowing_rho);
      for (double& mu : shadow_) mu *= m.shadowing_rho;
    }
    particle_log_likelihoods(likelihood(s, m), packet_log_likelihoods_);
    for (std::size_t i = 0; i < n; ++i) {
      // Roughening can push a particle out of the environment, where the prior is zero.
      logw_[i] = bounds_.contains(xs_[i], ys_[i]) ? logw_[i] + packet_log_likelihoods_[i]
                                                  : -std::numeric_limits<double>::infinity();
    }
  }
  record(s, m, first);
  normalise_and_estimate();
  if (last_ess_ < config_.resample_ess_fraction * static_cast<double>(xs_.size())) resample_and_roughen(rng);
}

void RingParticleFilter::record(const Sigma& s, const RingMeasurement& m, bool first) {
  // Every packet enters the grid: it weighs the re-injected particles, tests the cluster for rivals (with
  // ambiguity_margin > 0) and, after the join, is what a restart starts from.
  const PacketLikelihood l = likelihood(s, m);
  if (tracked()) {
    // The grid's cells keep their own shadowing means, under the particles' shared variance.
    const double rho = first ? 0.0 : m.shadowing_rho;
    grid_.add_with_state([&](const double* xs, const double* ys, std::size_t n, double* mu, double* out) {
      for (std::size_t k = 0; k < n; ++k) mu[k] *= rho;
      l.tracked_log_likelihoods(xs, ys, n, shadow_var_, mu, out);
    });
  } else {
    grid_.add([&](const double* xs, const double* ys, std::size_t n, double* out) {
      l.log_likelihoods(xs, ys, n, out);
    });
  }
  if (tracked()) shadow_var_.update();
  pos_sum_ += m.robot_xy;
  pos_sq_sum_ += m.robot_xy * m.robot_xy.transpose();
  last_ = Stored{m, s};
  ++updates_;
  information_ += 1.0 / m.noise_variance_scale;
}

void RingParticleFilter::add_evidence(const RingMeasurement& m) {
  const bool first = xs_.empty() && updates_ == 0;
  if (tracked() && !first) shadow_var_.predict(m.shadowing_rho);
  record(measurement(m), m, first);
}

void RingParticleFilter::normalise_and_estimate() {
  const auto n = xs_.size();
  double max_lw = -std::numeric_limits<double>::infinity();
  for (double lw : logw_) max_lw = std::max(max_lw, lw);
  shown_.resize(n);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = std::isfinite(max_lw) ? exp_or_zero(logw_[i] - max_lw) : 1.0;
    shown_[i] = {xs_[i], ys_[i], w};
    sum += w;
  }
  double sum_sq = 0.0;
  for (auto& p : shown_) {
    p.weight /= sum;
    sum_sq += p.weight * p.weight;
  }
  last_ess_ = 1.0 / sum_sq;
  // Keep the normalised log weights: without resampling they carry the history to the next range.
  for (std::size_t i = 0; i < n; ++i) logw_[i] = std::log(shown_[i].weight);

  // Dominant cluster, by a mean shift from the cloud's weighted mean.
  Eigen::Vector2d cloud_mean = Eigen::Vector2d::Zero();
  for (const auto& p : shown_) cloud_mean += p.weight * Eigen::Vector2d(p.x, p.y);
  estimate_ = cluster_from(cloud_mean);
  converged_ = information_ >= config_.min_updates - 1e-9 && lateral_spread_m() >= config_.min_lateral_spread_m &&
               estimate_.mass >= config_.min_cluster_mass &&
               estimate_.spread_m <= config_.max_spread_m &&
               last_ess_ >= config_.min_ess_fraction * static_cast<double>(n);
  // Last and only when the rest holds: the grid scan is the expensive part.
  if (converged_ && config_.ambiguity_margin > 0.0) converged_ = rival_margin() <= -config_.ambiguity_margin;
}

void RingParticleFilter::resample_and_roughen(common::Rng& rng) {
  const auto n = shown_.size();
  // Regularised PF (Musso, Oudjane & Le Gland 2001): jitter with a Gaussian kernel shaped like the
  // dominant cluster, bandwidth h = roughening * (4 / (N (d + 2)))^(1 / (d + 4)) (d = 2). Measured: a
  // kernel ~10x narrower let sharp likelihoods (sigma_dB = 2 near the mote) collapse the cloud onto a few
  // points, whose tiny covariance then froze a 1.4 m error into the EKF.
  const double h = config_.roughening * std::pow(4.0 / (static_cast<double>(n) * 4.0), 1.0 / 6.0);
  Eigen::Matrix2d kernel = h * h * estimate_.cov;
  kernel += Eigen::Matrix2d::Identity() * config_.min_roughening_m * config_.min_roughening_m;
  const Eigen::Matrix2d l = kernel.llt().matrixL();

  const double step = 1.0 / static_cast<double>(n);
  double u = rng.uniform() * step;
  double cum = shown_[0].weight;
  std::size_t src = 0;
  const std::vector<double> shadow_before = tracked() ? shadow_ : std::vector<double>{};
  std::vector<double> parent_x(n), parent_y(n);
  for (std::size_t i = 0; i < n; ++i) {
    while (u > cum && src + 1 < n) cum += shown_[++src].weight;
    if (tracked()) shadow_[i] = shadow_before[src];
    const Eigen::Vector2d e(rng.normal(), rng.normal());
    const Eigen::Vector2d j = l * e;
    parent_x[i] = shown_[src].x;
    parent_y[i] = shown_[src].y;
    xs_[i] = parent_x[i] + j.x();
    ys_[i] = parent_y[i] + j.y();
    logw_[i] = -std::log(static_cast<double>(n));
    u += step;
  }
  if (tracked() && last_) {
    // The shadowing mean is what the parent's place left unexplained of the packets; the jittered place
    // leaves that much more or less of the last one.
    const PacketLikelihood last = likelihood(last_->s, last_->m);
    std::vector<double> at_child(n), at_parent(n);
    last.residuals(xs_.data(), ys_.data(), n, at_child.data(), nullptr, nullptr);
    last.residuals(parent_x.data(), parent_y.data(), n, at_parent.data(), nullptr, nullptr);
    for (std::size_t i = 0; i < n; ++i) shadow_[i] += at_child[i] - at_parent[i];
  }
}

}  // namespace smartobj::core::slam

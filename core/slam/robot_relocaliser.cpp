#include "core/slam/robot_relocaliser.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "core/slam/motion_model.hpp"

namespace smartobj::core::slam {

namespace {
// Jitter added to every particle each time it moves: keeps a resampled cloud from collapsing onto copies of a
// few particles, and lets it follow a pose the odometry's increments alone would not reach.
constexpr double kJitterM = 0.02;
constexpr double kJitterRad = 0.01;
// A lost robot standing still still turns on the spot: its heading noise per metre of driving, as the EKF's.
constexpr double kHeadingNoisePerM = 0.05;
}  // namespace

RobotRelocaliser::RobotRelocaliser(const RelocalisationConfig& config, const EnvironmentBounds& bounds)
    : config_(config), bounds_(bounds) {}

RobotRelocaliser::Particle RobotRelocaliser::uniform_particle(common::Rng& rng) const {
  Particle p;
  p.fresh = true;
  p.pose = {rng.uniform(bounds_.min_x, bounds_.max_x), rng.uniform(bounds_.min_y, bounds_.max_y),
            common::wrap_angle(rng.uniform(-std::numbers::pi, std::numbers::pi))};
  return p;
}

void RobotRelocaliser::start(common::Rng& rng) {
  particles_.clear();
  particles_.reserve(static_cast<std::size_t>(config_.particles));
  for (int i = 0; i < config_.particles; ++i) particles_.push_back(uniform_particle(rng));
  pending_ = {};
  pending_distance_m_ = pending_turn_rad_ = 0.0;
  packets_ = 0;
  motes_heard_.clear();
  streak_ = 0;
}

void RobotRelocaliser::predict(const ports::OdometryIncrement& u) {
  pending_ = pending_.compose(apply_odometry({}, u.delta_distance_m, u.delta_theta_rad));
  pending_distance_m_ += std::abs(u.delta_distance_m);
  pending_turn_rad_ += std::abs(u.delta_theta_rad);
}

void RobotRelocaliser::move_particles(common::Rng& rng) {
  const double f = config_.motion_noise_fraction;
  const double sd_turn = f * pending_turn_rad_ + kHeadingNoisePerM * pending_distance_m_ + kJitterRad;
  for (Particle& p : particles_) {
    // The increment's translation scaled and its turn offset by noise, then placed in the particle's frame.
    const double scale = 1.0 + rng.normal(0.0, f);
    const common::Pose2D step{pending_.x * scale + rng.normal(0.0, kJitterM), pending_.y * scale + rng.normal(0.0, kJitterM),
                              pending_.theta + rng.normal(0.0, sd_turn)};
    p.pose = p.pose.compose(step);
    p.pose.x = std::clamp(p.pose.x, bounds_.min_x, bounds_.max_x);
    p.pose.y = std::clamp(p.pose.y, bounds_.min_y, bounds_.max_y);
  }
  pending_ = {};
  pending_distance_m_ = pending_turn_rad_ = 0.0;
}

void RobotRelocaliser::observe(int mote, const std::function<double(const Eigen::Vector2d&)>& log_likelihood,
                               common::Rng& rng) {
  observe_pose(mote, [&](const common::Pose2D& p) { return log_likelihood({p.x, p.y}); }, rng);
}

void RobotRelocaliser::observe_pose(int mote, const std::function<double(const common::Pose2D&)>& log_likelihood,
                                    common::Rng& rng) {
  if (particles_.empty()) return;
  move_particles(rng);
  for (Particle& p : particles_) {
    p.log_weight += log_likelihood(p.pose);
    p.fresh = false;
  }
  ++packets_;
  if (std::find(motes_heard_.begin(), motes_heard_.end(), mote) == motes_heard_.end()) motes_heard_.push_back(mote);
  normalise_and_resample(rng);
  count_convergence();
}

void RobotRelocaliser::observe_heading(double heading_rad, double sigma_rad, common::Rng& rng) {
  if (particles_.empty() || !std::isfinite(heading_rad) || !(sigma_rad > 0.0)) return;
  move_particles(rng);
  const double modulo = config_.heading_fix_modulo_rad;
  // The heading's noise, plus the jitter the cloud has: a fix far sharper than the cloud would leave one particle.
  const double var = sigma_rad * sigma_rad + 4.0 * kJitterRad * kJitterRad;
  const double floor = std::log(config_.outlier_probability + 1e-12);
  for (Particle& p : particles_) {
    double e = common::wrap_angle(heading_rad - p.pose.theta);
    if (modulo > 0.0) e = std::remainder(e, modulo);
    p.log_weight += std::max(-0.5 * e * e / var, floor);
    p.fresh = false;
  }
  normalise_and_resample(rng);
  count_convergence();
}

void RobotRelocaliser::normalise_and_resample(common::Rng& rng) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Particle& p : particles_) best = std::max(best, p.log_weight);
  if (!std::isfinite(best)) {
    for (Particle& p : particles_) p.log_weight = 0.0;
    return;
  }
  double sum = 0.0, sum2 = 0.0;
  for (Particle& p : particles_) {
    p.log_weight -= best;
    const double w = std::exp(p.log_weight);
    sum += w;
    sum2 += w * w;
  }
  const double n = static_cast<double>(particles_.size());
  if (sum * sum / sum2 >= 0.5 * n) return;
  // Systematic resampling, then uniform_share of the new cloud drawn anew (the kidnapped-robot particles).
  std::vector<Particle> next;
  next.reserve(particles_.size());
  const auto uniform = static_cast<std::size_t>(std::lround(config_.uniform_share * n));
  const std::size_t kept = particles_.size() - uniform;
  const double step = sum / static_cast<double>(kept);
  double target = rng.uniform() * step, acc = 0.0;
  std::size_t i = 0;
  for (std::size_t k = 0; k < kept; ++k) {
    while (i + 1 < particles_.size() && acc + std::exp(particles_[i].log_weight) < target) acc += std::exp(particles_[i++].log_weight);
    next.push_back({particles_[i].pose, 0.0, false});
    target += step;
  }
  for (std::size_t k = 0; k < uniform; ++k) next.push_back(uniform_particle(rng));
  particles_.swap(next);
}

RelocalisedPose RobotRelocaliser::estimate() const {
  RelocalisedPose out;
  if (particles_.empty()) return out;
  // The heading's dominant mode first: the best quarter turn of a histogram of the weights. The compass leaves
  // the cloud with up to four headings a quarter turn apart until the robot's motion tells them apart, and the
  // circular mean of all of them is none of them.
  constexpr int kBins = 72;
  std::array<double, kBins> hist{};
  double sw = 0.0;
  for (const Particle& p : particles_) {
    if (p.fresh) continue;
    const double w = std::exp(p.log_weight);
    const int b = static_cast<int>(std::floor((p.pose.theta + std::numbers::pi) / (2.0 * std::numbers::pi) * kBins));
    hist[static_cast<std::size_t>(std::clamp(b, 0, kBins - 1))] += w;
    sw += w;
  }
  if (!(sw > 0.0)) return out;
  int best_bin = 0;
  double best_mass = -1.0;
  for (int c = 0; c < kBins; ++c) {
    double m = 0.0;
    for (int k = -kBins / 8; k < kBins / 8; ++k) m += hist[static_cast<std::size_t>((c + k + kBins) % kBins)];
    if (m > best_mass) best_mass = m, best_bin = c;
  }
  const double centre = -std::numbers::pi + (best_bin + 0.5) * 2.0 * std::numbers::pi / kBins;
  double sc = 0.0, ss = 0.0, mode_w = 0.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Particle& p : particles_) {
    if (p.fresh) continue;
    const double w = std::exp(p.log_weight);
    mean += w * Eigen::Vector2d(p.pose.x, p.pose.y);
    if (std::abs(common::wrap_angle(p.pose.theta - centre)) > std::numbers::pi / 4) continue;
    sc += w * std::cos(p.pose.theta);
    ss += w * std::sin(p.pose.theta);
    mode_w += w;
  }
  mean /= sw;
  const double theta = std::atan2(ss, sc);
  Eigen::Matrix2d pos = Eigen::Matrix2d::Zero();
  double heading_var = 0.0;
  for (const Particle& p : particles_) {
    if (p.fresh) continue;
    const double w = std::exp(p.log_weight) / sw;
    const Eigen::Vector2d d(p.pose.x - mean.x(), p.pose.y - mean.y());
    pos += w * d * d.transpose();
    const double e = common::wrap_angle(p.pose.theta - theta);
    if (std::abs(e) <= std::numbers::pi / 4) heading_var += w * sw / mode_w * e * e;
  }
  out.pose = {mean.x(), mean.y(), theta};
  out.cov.setZero();
  out.cov.topLeftCorner<2, 2>() = 0.5 * (pos + pos.transpose());
  out.cov(2, 2) = heading_var;
  out.heading_share = mode_w / sw;
  return out;
}

bool RobotRelocaliser::converged_now() const {
  if (particles_.empty() || packets_ < config_.min_packets || static_cast<int>(motes_heard_.size()) < config_.min_motes)
    return false;
  const RelocalisedPose e = estimate();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(e.cov.topLeftCorner<2, 2>());
  return std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff())) < config_.found_sigma_m &&
         std::sqrt(std::max(0.0, e.cov(2, 2))) < config_.found_heading_sigma_rad &&
         e.heading_share >= config_.found_heading_share;
}

}  // namespace smartobj::core::slam

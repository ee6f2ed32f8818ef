#pragma once
// Per-mote particle filter for delayed initialisation, PAPER.md section 3.2.
// In three files: the SIR step with its per-packet likelihood (ring_particle_filter.cpp), the estimate and
// its rival test (ring_estimate.cpp), and the recoveries: re-drawn particles, exclusions, restart
// (ring_recovery.cpp).
//
// First range: particles on the annulus of radius r around the robot (Gaussian across the ring), plus a
// fraction drawn uniformly over the environment. Every further range: re-inject that fraction uniformly
// (so a wrong start is recoverable, as in the kidnapped-robot problem), weight every particle by the
// Gaussian likelihood of the range (SIR: the importance weights are updated on every range), compute the
// effective sample size, test convergence, and resample (systematic) when the ESS has dropped below
// resample_ess_fraction * N, with regularisation jitter (motes are static, so without it resampling
// collapses the cloud onto a few distinct points).
//
// Decisions:
//  - The likelihood works in the configured domain: range (z = eq. (1), sigma from the calibration table;
//    the first annulus uses sigma at the measured range as in the paper, the weights use sigma at each
//    particle's distance) or dB (z = P, sigma_dB: the exact log-normal model).
//  - The robot's position uncertainty widens the likelihood: var = var_z + (dz/drho)^2 u^T P_xy u, with u the
//    unit vector robot -> particle (first-order projection of the pose covariance on the range direction).
//  - Walls (optional, ranging::WallLossModel): each particle's expected power is eq. (1) minus the losses of
//    the walls between the robot and that particle, so a mote behind a wall is not pulled in by its quiet
//    packets. In the range domain the wall loss is given back to the packet before eq. (1) is inverted. The
//    first ring stays the free-space annulus: the importance weights then stay exact, and the annulus's
//    sigma_dB-wide spread covers a drywall's few dB.
//  - A small outlier floor, L = (1 - eps) N + eps / span, keeps one gross error from wiping out the
//    particles that are right (RSSI indoors has heavy tails).
//  - Correlated shadowing (optional, dB domain): either each packet's variance is inflated by the caller
//    (noise_variance_scale), or, with track_shadowing, every particle carries the mean of its link's
//    shadowing and the likelihood is the exact AR(1) one (correlated_shadowing.hpp says why it matters).
//    A re-injected particle gets its mean, like its weight, from the likelihood grid's cell. A roughened
//    particle's mean shifts by how much more or less of the last packet its new place leaves unexplained.
//    Approximation: the shared variance is updated as if the robot's position were known and no packet
//    an outlier, so it shrinks somewhat faster than each particle's own would (their means use the full
//    innovation variance and the inlier probability).
//  - Re-injected particles are weighted as what they are, uniform draws from the prior: as samples of the
//    posterior their importance weight is L(x) / Z relative to an average particle's 1 / N, with L(x) the
//    likelihood of all the packets so far at x and Z = E_prior[L] its mean over the environment, both read
//    from the likelihood grid (likelihood_grid.hpp; L at x's cell). Their total weight is then about their
//    share of the count, spent where the data say: they die where the posterior is empty and are a
//    posterior's worth where it is not, so a cloud on the wrong mode gives way to the right one as the
//    packets accumulate, and a wrong first ring is recovered from (the paper's kidnapped-robot case).
//    Why not the earlier rule, log w = sum over the last 30 packets' worth of [log L(x) - log L(cloud
//    mean)]: (1) the mean of a broad or two-lobed cloud is a poor place, so a fresh particle beat it by
//    e^2-e^11, the fresh ones took 99 % of the weight at once, and the resampled cloud collapsed onto one point
//    (measured in the office mission at 6 dB, seed 83: spread 1.71 m -> 0.05 m on one packet); (2) the
//    window forgot: a place the earlier packets had ruled out won on a stretch of weak recent ones, and the
//    cloud hopped between modes 4-5 m apart until one hop joined the EKF (seeds 5, 74). Each of the 4 motes
//    of 800 more than 5 m off there (seeds 5, 34, 74, 83) reached its wrong place in such a jump. Replayed on
//    the same 100 missions' data this rule alone leaves 2 motes that far off (seed 83's and a new one) and
//    takes the mean error from 0.705 to 0.625 m (bench/slam/README.md).
//  - The first ring is an importance sample: weight = likelihood / proposal density, the prior being
//    uniform over the environment (particles outside the bounds get zero weight).
//  - Convergence: a mean-shift step finds the dominant cluster (weight within cluster_radius_m of its mean);
//    converged when it holds >= min_cluster_mass of the weight (a single cluster), its spread
//    sqrt(lambda_max(cov)) <= max_spread_m, ESS >= min_ess_fraction * N, at least min_updates ranges were
//    used and the robot positions were not collinear (min_lateral_spread_m).
//    Statistics are taken over the cluster so the always-present recovery particles do not inflate them.
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/common/config_fields.hpp"
#include "core/common/rng.hpp"
#include "core/common/time.hpp"
#include "core/ranging/calibration_table.hpp"
#include "core/ranging/path_loss.hpp"
#include "core/ranging/wall_loss_model.hpp"
#include "core/slam/correlated_shadowing.hpp"
#include "core/slam/environment_bounds.hpp"
#include "core/slam/likelihood_grid.hpp"
#include "core/slam/measurement_model.hpp"
#include "core/slam/packet_likelihood.hpp"

namespace smartobj::core::slam {

struct RingParticleFilterConfig {
  int particles = 1000;
  double uniform_fraction = 0.05;       // PAPER.md 3.2: "about 5 %"
  double outlier_probability = 0.05;    // eps of the likelihood floor
  double roughening = 0.5;              // fraction of the regularised-PF optimal kernel bandwidth (.cpp)
  double min_roughening_m = 0.01;
  // The EKF refines after the join; the PF only has to be unambiguous (one cluster) and roughly right.
  double cluster_radius_m = 3.0;
  double min_cluster_mass = 0.85;       // below 1 - uniform_fraction: the recovery particles are not cluster
  double max_spread_m = 1.0;
  double min_ess_fraction = 0.1;       // a cloud carried by a few particles is not an estimate
  int min_updates = 10;               // packets' worth of information (a down-weighted packet counts less)
  // The robot positions of all ranges so far must not be collinear: sqrt(smallest eigenvalue of their
  // scatter) >= this. From a straight stretch the likelihood is mirror-symmetric about the robot's line,
  // so a single cluster there is a coin flip (measured: motes joined 5 m off on the first lawnmower lane).
  double min_lateral_spread_m = 0.3;
  // Resample when ESS < this fraction of N. Not on every range: along a straight stretch of the route the
  // likelihood is mirror-symmetric about the robot's line, and resampling every time lets random drift
  // pick one mirror mode, which the cluster test then accepts as converged (measured at sigma_dB = 2:
  // mote NEES ~100). Weighting still happens on every range (SIR); only the resampling is adaptive.
  double resample_ess_fraction = 0.5;
  // Not converged while a place farther than ambiguity_radius_m from the cluster explains all the packets
  // so far within ambiguity_margin (log-likelihood) of the best place near it (likelihood_grid.hpp):
  // e^3 = 20 to 1. A margin <= 0 turns the check off; the grid itself is always kept, for the weights of
  // the re-injected particles.
  double ambiguity_radius_m = 3.0;  // the cluster's own radius: a rival nearer than that is the same cluster
  double ambiguity_margin = 3.0;
  int ambiguity_grid_cells = 2048;
  // dB domain: track each particle's shadowing as a state (correlated_shadowing.hpp) instead of inflating
  // the packets' variance. The likelihood is then the exact one for AR(1) shadowing of sigma_db along the
  // route plus independent per-packet noise of independent_noise_db (fast fading and the register's
  // rounding); each packet's correlation with the previous one is RingMeasurement::shadowing_rho.
  // RangeOnlySlam sets both from RangeOnlySlamConfig::track_shadowing / independent_noise_db.
  bool track_shadowing = false;
  double independent_noise_db = 2.0;
  // Range domain: the packets are ranges measured as such (RingMeasurement::range_m, a range sensor's),
  // not eq. (1)'s inverse of their dBm. RangeOnlySlam sets it from its sensor's kind.
  bool ranges_measured = false;

  static constexpr const char* kDefinedIn = "core/slam/ring_particle_filter.hpp";
  // track_shadowing, independent_noise_db and ranges_measured are not listed: RangeOnlySlam sets them from its
  // own settings.
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using config::Range;
    v.field(c.particles, {"particles", "", Range::between(50, 1'000'000), "particles per initialising mote"});
    v.field(c.uniform_fraction, {"uniform_fraction", "", Range::between(0, 0.5), "share of particles redrawn uniformly over the environment (PAPER.md 3.2: about 5 %)"});
    v.field(c.outlier_probability, {"outlier_probability", "", Range::between(0, 0.5), "floor of a packet's likelihood: the chance it is an outlier"});
    v.field(c.roughening, {"roughening", "", Range::between(0, 10), "resampling jitter, as a fraction of the regularised-PF optimal bandwidth"});
    v.field(c.min_roughening_m, {"min_roughening_m", "m", Range::between(0, 10), "least resampling jitter"});
    v.field(c.cluster_radius_m, {"cluster_radius_m", "m", Range::between(0.1, 100), "radius of the dominant cluster the convergence test looks at"});
    v.field(c.min_cluster_mass, {"min_cluster_mass", "", Range::between(0, 1), "converged: at least this weight inside the cluster"});
    v.field(c.max_spread_m, {"max_spread_m", "m", Range::between(0.01, 100), "converged: the cluster's largest sigma at most this"});
    v.field(c.min_ess_fraction, {"min_ess_fraction", "", Range::between(0, 1), "converged: effective sample size at least this fraction of the particles"});
    v.field(c.min_updates, {"min_updates", "", Range::between(1, 100000), "converged: at least this many packets' worth of information"});
    v.field(c.min_lateral_spread_m, {"min_lateral_spread_m", "m", Range::between(0, 100), "converged: the robot positions of the packets at least this far off a line"});
    v.field(c.resample_ess_fraction, {"resample_ess_fraction", "", Range::between(0, 1), "resample when the effective sample size falls below this fraction"});
    v.field(c.ambiguity_radius_m, {"ambiguity_radius_m", "m", Range::between(0.1, 100), "a rival place must be at least this far from the cluster"});
    v.field(c.ambiguity_margin, {"ambiguity_margin", "", Range::between(0, 1000), "not converged while a rival place explains the packets within this log-likelihood; 0: off"});
    v.field(c.ambiguity_grid_cells, {"ambiguity_grid_cells", "", Range::between(16, 1'000'000), "cells of the likelihood grid over the environment"});
  }
};

// What the filter is told by each packet: the robot position (and its uncertainty) and the measurement.
struct RingMeasurement {
  Eigen::Vector2d robot_xy;
  Eigen::Matrix2d robot_xy_cov = Eigen::Matrix2d::Zero();
  double rssi_dbm = 0.0;
  double range_m = 0.0;               // with RingParticleFilterConfig::ranges_measured: the range, calibrated
  double noise_variance_scale = 1.0;  // > 1 for a packet whose shadowing is correlated with earlier ones
  double shadowing_rho = 0.0;         // that correlation with the mote's previous packet (0: independent)
};

struct Particle {
  double x = 0.0;
  double y = 0.0;
  double weight = 0.0;   // normalised, sums to 1 after each update
};

struct ClusterEstimate {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov = Eigen::Matrix2d::Identity();
  double mass = 0.0;          // weight inside the cluster
  double spread_m = 0.0;      // sqrt(largest eigenvalue of cov)
  // Tracked shadowing: the cluster's shadowing mean, its variance and its covariance with (x, y).
  double shadowing_mean = 0.0;
  double shadowing_var = 0.0;
  Eigen::Vector2d shadowing_cross = Eigen::Vector2d::Zero();
};

class RingParticleFilter {
 public:
  RingParticleFilter(const RingParticleFilterConfig& config, const EnvironmentBounds& bounds,
                     MeasurementDomain domain, const ranging::PathLossModel& model,
                     const ranging::CalibrationTable& table, double sigma_db,
                     ranging::WallLossModel walls = {});

  // First packet: seed the annulus. Later packets: SIR step.
  void update(const RingMeasurement& m, common::Rng& rng);

  // The mote is not in `disc` (RangeOnlySlam::exclude): from now on the prior is zero there. Particles inside
  // are drawn again uniformly outside every excluded disc and weighted against the recent packets, as
  // recovery particles are; the convergence test runs again.
  void exclude(const ExcludedDisc& disc, common::Rng& rng);

  // After the join, RangeOnlySlam keeps the filter as the mote's record of all its packets: a packet then
  // enters the likelihood grid (and the counts of updates, information and robot positions) only, and the
  // particles are left as they were.
  void add_evidence(const RingMeasurement& m);
  // Start again from all the packets so far (the mote left the EKF, RangeOnlySlam::reinitialise): every
  // particle drawn from the grid's posterior (LikelihoodGrid::sample), its shadowing mean its cell's, equal
  // weights, and the convergence test run on that cloud. Why not a new ring fed with the latest packets: a
  // mote joined on the wrong mode is found out by its recent packets, but where it is instead is told by
  // all of them (measured in the office mission at 6 dB, seed 5: the mug, re-initialised from its
  // monitor's window, went to a third place 5.6 m off).
  void restart(common::Rng& rng);
  // As rival_margin, around `point` (the mote's EKF estimate, after the join).
  double rival_margin_at(const Eigen::Vector2d& point) const;

  bool converged() const { return converged_; }
  int updates() const { return updates_; }
  // sqrt of the smallest eigenvalue of the scatter of the robot positions used so far.
  double lateral_spread_m() const;
  double last_ess() const { return last_ess_; }
  const ClusterEstimate& estimate() const { return estimate_; }
  // Where all the packets so far put the mote, read off the likelihood grid instead of the particles: the
  // mean and covariance of the grid's posterior within cluster_radius_m of its best cell (mass: that region's
  // share of the posterior; no shadowing terms). What RangeOnlySlam reports for a mote still initialising.
  // Why not the cloud's cluster: while the posterior has two modes, which one the particles' dominant
  // cluster sits on is a matter of their random stream (office mission at 6 dB, seed 69: the run's own robot
  // put the shoe box 0.4 m from the truth, the benchmark's replay of the same packets, with another stream,
  // 5.6 m off), where the grid, the same likelihood without sampling, is the same for every stream. The
  // cloud's estimate if the grid weighs no place (no finite log-likelihood).
  ClusterEstimate posterior_mode() const;
  // Log-likelihood of the best place outside ambiguity_radius_m of the cluster minus the best inside (< 0:
  // the cluster is the better explanation); -inf while nothing lies outside.
  double rival_margin() const;
  // The weighted cloud of the last update (before resampling), for drawing.
  const std::vector<Particle>& particles() const { return shown_; }
  // The log-likelihood of all the packets so far, per cell (likelihood_grid.hpp): for diagnostics that ask
  // what the filter's own model says of a place (bench/slam/bench_far_motes.cpp).
  const LikelihoodGrid& likelihood_grid() const { return grid_; }

 private:
  struct Sigma {
    double z;      // measurement as used in the likelihood (range m or dBm)
    double var_z;  // its variance without pose uncertainty
  };
  Sigma measurement(const RingMeasurement& m) const;
  double dz_drho(double rho) const;
  double expected_z(double rho) const;
  // The packet's likelihood, for any number of places at once (packet_likelihood.hpp).
  PacketLikelihood likelihood(const Sigma& s, const RingMeasurement& m) const;
  // One packet at every particle, into out (tracked: also updates shadow_).
  void particle_log_likelihoods(const PacketLikelihood& l, std::vector<double>& out);
  bool tracked() const { return config_.track_shadowing && domain_ == MeasurementDomain::kDb; }
  void seed(const RingMeasurement& m, common::Rng& rng);
  // The packet into the grid, the counters and last_ (shadow_var_ already predicted to it).
  void record(const Sigma& s, const RingMeasurement& m, bool first);
  void normalise_and_estimate();
  // The cluster a mean shift with a flat kernel of radius cluster_radius_m reaches from `start`.
  ClusterEstimate cluster_from(Eigen::Vector2d start) const;
  void resample_and_roughen(common::Rng& rng);
  void draw_uniform(Particle& p, common::Rng& rng) const;
  // Particle i replaced by a uniform draw over the environment, weighted L(x) / Z against an average
  // particle's 1 / N; log_z = log Z, the grid's LikelihoodGrid::log_mean_likelihood().
  void redraw_uniform(std::size_t i, double log_z, common::Rng& rng);

  RingParticleFilterConfig config_;
  EnvironmentBounds bounds_;
  double free_area_;  // of bounds_ without its excluded discs: the uniform prior's density is 1 / free_area_
  MeasurementDomain domain_;
  ranging::PathLossModel model_;
  ranging::CalibrationTable table_;
  double sigma_db_;
  ranging::WallLossModel walls_;
  double floor_density_;  // the outlier floor's density, computed once rather than per particle and packet
  LikelihoodGrid grid_;

  struct Stored {
    RingMeasurement m;
    Sigma s;
  };
  std::vector<double> xs_, ys_, logw_;
  std::vector<double> packet_log_likelihoods_;  // one packet's, at the particles
  std::vector<double> shadow_;      // tracked shadowing: each particle's shadowing mean (dB)
  ShadowingVariance shadow_var_;    // and its variance, the same for every particle
  std::optional<Stored> last_;        // the last packet, for the roughened particles' shadowing means
  Eigen::Vector2d pos_sum_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d pos_sq_sum_ = Eigen::Matrix2d::Zero();
  std::vector<Particle> shown_;
  ClusterEstimate estimate_;
  double last_ess_ = 0.0;
  int updates_ = 0;
  double information_ = 0.0;          // sum of 1 / noise_variance_scale over the updates
  bool converged_ = false;
};

}  // namespace smartobj::core::slam

// RangeOnlySlam's watch on its own robot pose: declared lost when many mapped motes disagree with it at once
// (pose_consistency_monitor.hpp), found again from the map by the pose search (robot_relocaliser.hpp).
#include <cmath>
#include <numbers>

#include "core/slam/range_only_slam.hpp"

namespace smartobj::core::slam {

namespace {
// Packets of motes still initialising held while lost; past this the oldest go (a robot lost for many minutes).
constexpr std::size_t kMaxHeldPackets = 4096;
// An outlier reading is spread over this span: dBm for RSSI (the CC2420's useful range), metres for a range.
constexpr double kOutlierSpanDb = 60.0;
// The found pose's covariance is at least this: the search's cloud is a few thousand particles, and a cloud
// that looks sharper than that says nothing more.
constexpr double kFoundPositionVarFloor = 0.1 * 0.1;
constexpr double kFoundHeadingVarFloor = 0.03 * 0.03;
}  // namespace

bool RangeOnlySlam::robot_declared_lost(std::uint16_t id, double innovation, double r, double hph,
                                        double nominal_variance, common::Time time) {
  if (!config_.relocalisation.enabled || time < rearm_at_) return false;
  pose_monitor_.add(time, id, innovation, r, hph, nominal_variance);
  if (!pose_monitor_.robot_lost(time)) return false;
  ++times_lost_;
  pose_monitor_.clear();
  relocalisation_rng_.emplace(rng_.next_u64());
  relocaliser_.emplace(config_.relocalisation, config_.bounds);
  relocaliser_->start(*relocalisation_rng_);
  return true;
}

std::optional<RangeOnlySlam::PlacedMote> RangeOnlySlam::placed(std::uint16_t id) const {
  if (ekf_.has_mote(id)) return PlacedMote{ekf_.mote_mean(id), ekf_.mote_cov(id)};
  const auto it = pending_.find(id);
  if (it == pending_.end() || !it->second.pf || it->second.pf->updates() == 0) return std::nullopt;
  const ClusterEstimate mode = it->second.pf->posterior_mode();
  if (mode.mass < config_.relocalisation.placed_mass || !(mode.spread_m < config_.relocalisation.placed_sigma_m))
    return std::nullopt;
  return PlacedMote{mode.mean, mode.cov};
}

std::pair<double, double> RangeOnlySlam::expected_reading(const Eigen::Vector2d& at, const Eigen::Vector2d& mote) const {
  const double dist = std::max((mote - at).norm(), kMinLinearisableDistanceM);
  const ranging::SensorCalibration cal = calibration();
  if (ranges())
    return {config_.sensor.expected(dist, config_.path_loss, cal), config_.sensor.slope(dist, config_.path_loss, cal)};
  ranging::PathLossModel path_loss = config_.path_loss;
  path_loss.a_dbm += cal.a_offset_db;
  path_loss.n_p += cal.n_p_offset;
  return {path_loss.expected_dbm(dist) - config_.walls.loss_db(at, mote), path_loss.dbm_slope_per_m(dist)};
}

bool RangeOnlySlam::watch_pending(std::uint16_t id, double z, const Decorrelation& d, common::Time time) {
  // Watched where a mapped mote is (join() says where the innovation monitor is meaningful).
  if (!config_.relocalisation.enabled || config_.init != InitMethod::kParticleFilter ||
      config_.domain != MeasurementDomain::kDb || ranges())
    return false;
  const std::optional<PlacedMote> mote = placed(id);
  if (!mote) return false;
  const Eigen::Vector2d at = ekf_.robot_xy();
  const Eigen::Vector2d delta = mote->mean - at;
  if (delta.norm() < kMinLinearisableDistanceM) return false;
  const auto [expected, slope] = expected_reading(at, mote->mean);
  const Eigen::Vector2d u = delta.normalized();
  const double hph = slope * slope * u.dot((mote->cov + ekf_.pose_cov().topLeftCorner<2, 2>()) * u);
  const double nominal = config_.sigma_db * config_.sigma_db;
  return robot_declared_lost(id, z - expected, nominal * d.inflation, hph, nominal, time);
}

double RangeOnlySlam::fix_log_likelihood(const CameraFix& fix, const PlacedMote& mote, const common::Pose2D& at) const {
  const Eigen::Vector2d delta = mote.mean - Eigen::Vector2d(at.x, at.y);
  const double dist = std::max(delta.norm(), kMinLinearisableDistanceM);
  const Eigen::Vector2d u = delta / dist, n(-u.y(), u.x());
  // The mote's own uncertainty along the line of sight widens the range, across it the bearing.
  const double var_range = fix.sigma_range_m * fix.sigma_range_m + u.dot(mote.cov * u);
  const double var_bearing = fix.sigma_bearing_rad * fix.sigma_bearing_rad + n.dot(mote.cov * n) / (dist * dist);
  const double e_range = fix.range_m - dist;
  const double e_bearing = common::wrap_angle(fix.bearing_rad - (std::atan2(delta.y(), delta.x()) - at.theta));
  const double gauss = std::exp(-0.5 * (e_range * e_range / var_range + e_bearing * e_bearing / var_bearing)) /
                       (2.0 * std::numbers::pi * std::sqrt(var_range * var_bearing));
  // A fix of the wrong object (a look-alike) is an outlier spread over the building and every bearing.
  const double eps = config_.relocalisation.outlier_probability;
  const double span = std::hypot(config_.bounds.width(), config_.bounds.height()) * 2.0 * std::numbers::pi;
  return std::log((1.0 - eps) * gauss + eps / span + 1e-300);
}

double RangeOnlySlam::packet_log_likelihood(double z, const Decorrelation& d, const Eigen::Vector2d& at,
                                            const Eigen::Vector2d& mote, const Eigen::Matrix2d& mote_cov) const {
  const Eigen::Vector2d delta = mote - at;
  const double dist = std::max(delta.norm(), kMinLinearisableDistanceM);
  const auto [expected, slope] = expected_reading(at, mote);
  double variance = 0.0, span = kOutlierSpanDb;
  if (ranges()) {
    const double s = range_sigma(dist);
    variance = s * s;
    span = std::hypot(config_.bounds.width(), config_.bounds.height());
  } else {
    // The inflation of correlated shadowing: consecutive packets of a mote are worth a fraction of one each.
    variance = config_.sigma_db * config_.sigma_db * d.inflation;
  }
  const Eigen::Vector2d u = delta / dist;
  variance += slope * slope * u.dot(mote_cov * u);  // the mote's own uncertainty along the line of sight
  const double e = z - expected;
  const double eps = config_.relocalisation.outlier_probability;
  const double gauss = std::exp(-0.5 * e * e / variance) / std::sqrt(2.0 * std::numbers::pi * variance);
  return std::log((1.0 - eps) * gauss + eps / span + 1e-300);
}

void RangeOnlySlam::observe_while_lost(std::uint16_t id, double z, const Decorrelation& d, common::Time time) {
  const std::optional<PlacedMote> mote = placed(id);
  if (!ekf_.has_mote(id)) {
    // Heard from a pose that is wrong: held until the correction is known.
    if (held_.size() >= kMaxHeldPackets) held_.erase(held_.begin());
    held_.push_back({id, ring_measurement(z, d), time});
  }
  if (!mote) return;
  relocaliser_->observe(id, [&](const Eigen::Vector2d& at) { return packet_log_likelihood(z, d, at, mote->mean, mote->cov); },
                        *relocalisation_rng_);
  relocalise_if_found(time);
}

void RangeOnlySlam::relocalise_if_found(common::Time time) {
  if (!relocaliser_->found()) return;
  const RelocalisedPose found = relocaliser_->estimate();
  Eigen::Matrix3d cov = found.cov;
  cov(0, 0) += kFoundPositionVarFloor;
  cov(1, 1) += kFoundPositionVarFloor;
  cov(2, 2) += kFoundHeadingVarFloor;
  // The EKF's pose has followed the odometry alone since the robot was lost: the held packets' positions are
  // in that frame, and the correction from it to the found pose moves them.
  const common::Pose2D correction = found.pose.compose(ekf_.pose().inverse());
  ekf_.reset_pose(found.pose, cov);
  relocaliser_.reset();
  ++relocalisations_;
  rearm_at_ = time + common::Time::from_seconds(config_.relocalisation.rearm_s);
  // Every window of innovations was taken against the wrong pose.
  for (auto& [id, book] : book_) {
    if (book.monitor) book.monitor->clear();
    book.recent.clear();
  }
  std::vector<HeldPacket> held;
  held.swap(held_);
  for (HeldPacket& h : held) {
    if (ekf_.has_mote(h.id)) continue;  // joined from an earlier held packet
    const common::Point2D at = correction.transform({h.m.robot_xy.x(), h.m.robot_xy.y()});
    h.m.robot_xy = {at.x, at.y};
    h.m.robot_xy_cov = cov.topLeftCorner<2, 2>();
    feed_initialiser(h.id, h.m, h.time);
  }
}

}  // namespace smartobj::core::slam

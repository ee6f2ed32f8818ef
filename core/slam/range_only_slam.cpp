#include "core/slam/range_only_slam.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <utility>

#include <Eigen/LU>

namespace smartobj::core::slam {

const char* to_string(InitMethod m) { return m == InitMethod::kParticleFilter ? "pf" : "trilateration"; }

namespace {
ranging::CalibrationTable table_for(const RangeOnlySlamConfig& c) {
  using ranging::RangeSensorKind;
  if (c.sensor.kind == RangeSensorKind::kGaussianRange) return c.sensor.gaussian_table();
  // A table sensor without its table is refused at the boundary (validate_sensor_setup).
  assert(c.sensor.kind != RangeSensorKind::kTable || c.calibration);
  return c.calibration ? *c.calibration : ranging::CalibrationTable::analytic(c.path_loss, c.sigma_db);
}

bool tracks_shadowing(const RangeOnlySlamConfig& c) {
  return c.track_shadowing && c.domain == MeasurementDomain::kDb && c.init == InitMethod::kParticleFilter &&
         !c.sensor.measures_range();
}

// The prior sigmas of the calibration states this sensor kind has (0: none); A and n_p in the dB domain only,
// where the update is on the dBm itself.
std::array<double, 2> calibration_sigmas(const RangeOnlySlamConfig& c) {
  const SensorCalibrationPrior& p = c.self_calibration;
  if (c.sensor.measures_range()) return {p.range_scale_sigma, p.range_bias_sigma_m};
  if (c.domain == MeasurementDomain::kDb) return {p.a_dbm_sigma, p.n_p_sigma};
  return {0.0, 0.0};
}
}  // namespace

std::optional<std::string> sensor_setup_problem(const RangeOnlySlamConfig& c) {
  if (c.sensor.kind == ranging::RangeSensorKind::kTable && !c.calibration)
    return "sensor.kind table reads its range sigma from a calibration table, and none is given";
  // Ranges are divided by 1 + scale + the estimated scale error: 3 sigma of the prior must keep that positive.
  if (c.sensor.kind != ranging::RangeSensorKind::kRssi &&
      1.0 + c.sensor.scale - 3.0 * c.self_calibration.range_scale_sigma <= 0.1)
    return "sensor.scale with 3 self_calibration.range_scale_sigma below it reaches a range scale of 0.1 or less";
  return std::nullopt;
}

RangeOnlySlam::RangeOnlySlam(RangeOnlySlamConfig config, common::Rng rng)
    : config_(std::move(config)),
      table_(table_for(config_)),
      rng_(rng),
      ekf_(config_.initial_pose, config_.initial_pose_cov, config_.motion, config_.odometry_bias,
           tracks_shadowing(config_) ? config_.sigma_db : 0.0, calibration_sigmas(config_)),
      median_(config_.median_window),
      pose_monitor_(config_.relocalisation) {}

void RangeOnlySlam::predict(const ports::OdometryIncrement& u) {
  ekf_.predict(u);
  if (relocaliser_) relocaliser_->predict(u);
  travelled_m_ += std::abs(u.delta_distance_m);
}

bool RangeOnlySlam::add_known_mote(std::uint16_t id, const Eigen::Vector2d& mean, const Eigen::Matrix2d& offset_cov,
                                   common::Time time) {
  if (ekf_.has_mote(id) || pending_.count(id) != 0) return false;
  join(id, mean, offset_cov, time);
  return true;
}

Eigen::Matrix2d RangeOnlySlam::calibration_jacobian(const Eigen::Vector2d& mean,
                                                    const std::vector<Eigen::Vector2d>& heard) const {
  // The initialiser's estimate is (near) the weighted least-squares fit of the readings z_i = h(|m - p_i|, c)
  // for the calibration c it read them with; moving c moves the fit by J = -(H^T W H)^-1 H^T W G, H_i =
  // slope_i u_i^T the geometry's rows, G_i the readings' calibration gradient, W their inverse variances.
  // From packets heard at one place J is -g / slope along the line of sight.
  const ranging::SensorCalibration cal = calibration();
  ranging::PathLossModel path_loss = config_.path_loss;
  path_loss.a_dbm += cal.a_offset_db;
  path_loss.n_p += cal.n_p_offset;
  Eigen::Matrix2d hwh = Eigen::Matrix2d::Zero(), hwg = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : heard) {
    const Eigen::Vector2d delta = mean - p;
    const double d = delta.norm();
    if (!(d > kMinLinearisableDistanceM)) continue;
    const double slope = config_.sensor.slope(d, path_loss, cal);
    const Eigen::Vector2d h = slope * delta / d;
    const double sigma = ranges() ? range_sigma(d) : config_.sigma_db;
    const double w = 1.0 / (sigma * sigma);
    const std::array<double, 2> g = config_.sensor.calibration_gradient(d, config_.path_loss);
    hwh += w * h * h.transpose();
    hwg += w * h * Eigen::RowVector2d(g[0], g[1]);
  }
  // A small ridge keeps a fit from nearly collinear places finite; the initialisers refuse those anyway.
  hwh += Eigen::Matrix2d::Identity() * 1e-9 * std::max(hwh.trace(), 1e-12);
  return -hwh.inverse() * hwg;
}

void RangeOnlySlam::join(std::uint16_t id, const Eigen::Vector2d& mean, const Eigen::Matrix2d& offset_cov,
                         common::Time time, const ShadowingJoin& shadowing, bool from_packets) {
  ekf_.add_mote(id, mean, offset_cov, shadowing,
                from_packets && ekf_.estimates_calibration() ? calibration_jacobian(mean, book_[id].heard)
                                                             : Eigen::Matrix2d::Zero());
  Book& book = book_[id];
  book.init_time = time;
  // Watched only where the test is meaningful (measured in the hall, 100 seeds):
  //  - the trilateration baseline stays the paper's older method as published: re-initialised from a
  //    window of recent packets, which mostly lie along one stretch of the route, it thrashes (4 dB, range
  //    domain: 966 re-initialisations, mean error 1.80 -> 3.26 m);
  //  - range-domain innovations are biased by construction (inverting eq. (1) overestimates ranges by
  //    ~27 % at 6 dB), so the monitor flags good motes (6 dB: 546 re-initialisations, 17 -> 89 diverged).
  //  - a range sensor's filter is not watched either: at 0.1 m its innovations are dominated by the robot's
  //    drift, which is shared by every packet of a window, and the monitor reads that as a biased mote
  //    (tests/core/slam/sensor_calibration_test.cpp's loop, the calibration given: 3-9 re-initialisations
  //    per mote, mean mote error 0.43 m against 0.26 m unwatched).
  if (config_.init == InitMethod::kParticleFilter && config_.domain == MeasurementDomain::kDb && !ranges())
    book.monitor.emplace(config_.reinitialisation);
  book.recent = InformationWindow<RingMeasurement>(config_.reinitialisation.window_packets);
  book.evidence.reset();
  if (const auto it = pending_.find(id); it != pending_.end()) {
    if (book.monitor && it->second.pf) book.evidence = std::move(it->second.pf);
    pending_.erase(it);
  }
}

double RangeOnlySlam::range_sigma(double distance_m) const { return table_.sigma_at(distance_m); }

std::optional<RangeOnlySlam::Decorrelation> RangeOnlySlam::decorrelation(Book& book) {
  // Shadowing is RSSI's: a range sensor's errors are taken as independent from reading to reading.
  if (config_.shadowing_decorrelation_m <= 0.0 || ranges()) return Decorrelation{};
  Decorrelation d;
  if (book.travelled_at_last_use_m) {
    d.rho = std::exp(-(travelled_m_ - *book.travelled_at_last_use_m) / config_.shadowing_decorrelation_m);
    if (d.rho > kMaxShadowingCorrelation) return std::nullopt;
    d.inflation = (1.0 + d.rho) / (1.0 - d.rho);
  }
  book.travelled_at_last_use_m = travelled_m_;
  return d;
}

ranging::SensorCalibration RangeOnlySlam::calibration() const {
  const SensorCalibrationEstimate e = ekf_.calibration();
  ranging::SensorCalibration c;
  if (ranges()) {
    c.range_scale = e.first;
    c.range_bias_m = e.second;
  } else {
    c.a_offset_db = e.first;
    c.n_p_offset = e.second;
  }
  return c;
}

double RangeOnlySlam::calibrated_range(double z) const {
  const ranging::SensorCalibration c = calibration();
  // An estimate driven beyond its prior's 3 sigma (refused at set-up) must still not flip or blow up a range.
  return (z - config_.sensor.bias_m - c.range_bias_m) / std::max(0.1, 1.0 + config_.sensor.scale + c.range_scale);
}

void RangeOnlySlam::observe(const RangeObservation& obs) {
  // A range sensor's filter has nothing to read in a packet without a range (a mote heard by power alone).
  if (ranges() && !obs.range_m) return;
  const double p = median_.push(obs.mote_id, ranges() ? *obs.range_m : obs.rssi_dbm);
  Book& book = book_[obs.mote_id];
  ++book.observations;
  const std::optional<Decorrelation> d = decorrelation(book);
  if (!d) return;
  if (ekf_.estimates_calibration()) book.heard.push_back(ekf_.robot_xy());
  if (relocaliser_) {
    observe_while_lost(obs.mote_id, p, *d, obs.time);
  } else if (ekf_.has_mote(obs.mote_id)) {
    ekf_update(obs.mote_id, p, *d, obs.time);
  } else if (watch_pending(obs.mote_id, p, *d, obs.time)) {
    observe_while_lost(obs.mote_id, p, *d, obs.time);
  } else {
    feed_initialiser(obs.mote_id, ring_measurement(p, *d), obs.time);
  }
}

RingMeasurement RangeOnlySlam::ring_measurement(double z, const Decorrelation& d) const {
  RingMeasurement m;
  m.robot_xy = ekf_.robot_xy();
  m.robot_xy_cov = ekf_.pose_cov().topLeftCorner<2, 2>();
  if (ranges()) {
    // The particle filter sees the range with the calibration estimated so far divided out (taking that
    // calibration's uncertainty as extra independent noise per range made its clouds wider and its joins
    // worse: the loop of tests/core/slam/sensor_calibration_test.cpp, mean mote error 0.83 -> 1.32 m).
    m.range_m = calibrated_range(z);
  } else {
    m.rssi_dbm = z;
  }
  m.noise_variance_scale = d.inflation;
  m.shadowing_rho = d.rho;
  return m;
}

void RangeOnlySlam::ekf_update(std::uint16_t id, double rssi_dbm, const Decorrelation& d, common::Time time) {
  const double inflation = d.inflation;
  const RingMeasurement before = ring_measurement(rssi_dbm, d);
  Book& book = book_[id];
  // Before the EKF moves the robot, as the particle filter would have had it.
  if (book.evidence) book.evidence->add_evidence(before);
  // First, so that a packet skipped below still decays the state: decorrelation() has moved the travel
  // mark, and the next packet's rho is counted from here.
  ekf_.predict_shadowing(id, d.rho);
  // Eq. (1) as calibrated so far (the nominal model, to the bit, without calibration states).
  ranging::PathLossModel path_loss = config_.path_loss;
  const ranging::SensorCalibration cal = calibration();
  if (!ranges()) {
    path_loss.a_dbm += cal.a_offset_db;
    path_loss.n_p += cal.n_p_offset;
  }
  const MeasurementPrediction pred = predict_measurement(domain(), ekf_.robot_xy(), ekf_.mote_mean(id), path_loss);
  // On top of the mote the range Jacobian is undefined and the dB model explodes: skip, as a real
  // robot would (it is then close enough to see the object anyway).
  if (pred.distance_m < kMinLinearisableDistanceM) return;
  ScalarMeasurement m;
  m.d_robot = pred.d_robot;
  m.d_mote = pred.d_mote;
  SecondOrderTerms so;
  if (config_.second_order) so = second_order(id, path_loss);
  double independent_variance = 0.0;  // the packet's variance were it not correlated with the last one
  // The walls between the estimates: an offset on h (dB) or power given back before eq. (1) (range); a
  // range sensor's reading is taken as it is.
  const double wall_db = ranges() ? 0.0 : config_.walls.loss_db(ekf_.robot_xy(), ekf_.mote_mean(id));
  if (ranges()) {
    fill_range_update(m, rssi_dbm, pred, so, independent_variance);
  } else if (config_.domain == MeasurementDomain::kRange) {
    // Sigma at the predicted distance, not the measured one: a short (loud) reading would otherwise get
    // a small sigma and pull the estimate in, a systematic bias towards the robot.
    const double s = range_sigma(pred.distance_m);
    m.innovation = config_.path_loss.range_from_dbm(rssi_dbm + wall_db) - (pred.h + so.mean);
    m.variance = s * s * inflation + so.variance;
    independent_variance = s * s + so.variance;
  } else {
    m.innovation = rssi_dbm - (pred.h - wall_db + so.mean);
    m.variance = config_.sigma_db * config_.sigma_db * inflation + so.variance;
    independent_variance = config_.sigma_db * config_.sigma_db + so.variance;
    if (ekf_.estimates_calibration()) m.d_calibration = config_.sensor.calibration_gradient(std::max(pred.distance_m, kMinLinearisableDistanceM), config_.path_loss);
  }
  // The monitor's view: the innovation against the map alone, with the inflated variance it is built for.
  const double monitor_innovation = m.innovation, monitor_variance = m.variance;
  double monitor_hph = 0.0;
  if (ekf_.has_shadowing_states()) {
    // Tracked: the packet is the map's prediction plus the link's shadowing state, with only the
    // independent noise on top. H P H^T without the shadowing block is what the monitor compares against.
    m.innovation -= ekf_.shadowing_mean(id);
    m.variance = config_.independent_noise_db * config_.independent_noise_db + so.variance;
    m.d_shadowing = 1.0;
    ScalarMeasurement map_only = m;
    map_only.d_shadowing = 0.0;
    monitor_hph = ekf_.predicted_variance(id, map_only);
  }
  const UpdateOutcome out = ekf_.update(id, m, config_.gate_nis);
  if (!out.applied) ++book.rejected;
  if (!book.monitor) return;
  if (!ekf_.has_shadowing_states()) monitor_hph = out.innovation_variance - m.variance;
  book.monitor->add(monitor_innovation, monitor_variance, monitor_hph, independent_variance);
  book.recent.push(before, 1.0 / inflation);
  if (robot_declared_lost(id, monitor_innovation, monitor_variance, monitor_hph, independent_variance, time)) return;
  // Re-initialised too when the estimate has left the environment, where the particle filter's prior (and
  // the world) has no mote: the EKF, which knows nothing of the bounds, can drag a mote that joined on the
  // wrong mode through a wall and out, explaining quiet packets by distance (measured in the office mission
  // at 6 dB, seed 83: the mug's estimate walked from (4.4, 6.6) to (4.1, 8.8), 0.8 m north of the building).
  // The margin lets a mote on the boundary, estimated a little beyond it by noise, stay.
  const Eigen::Vector2d mote = ekf_.mote_mean(id);
  const bool left_environment =
      config_.reinitialisation.enabled && !config_.bounds.in_box(mote.x(), mote.y(), config_.left_environment_margin_m);
  const bool outexplained = config_.reinitialisation.enabled && config_.rival_margin > 0.0 && book.evidence &&
                            book.evidence->rival_margin_at(mote) > config_.rival_margin;
  if (book.monitor->inconsistent() || left_environment || outexplained) reinitialise(id, time);
}

SecondOrderTerms RangeOnlySlam::second_order(std::uint16_t id, const ranging::PathLossModel& path_loss) const {
  const Eigen::Vector2d delta = ekf_.mote_mean(id) - ekf_.robot_xy();
  SecondOrderTerms so = second_order_terms(domain(), delta, ekf_.relative_cov(id), path_loss);
  // A range sensor reads (1 + s) d: its curvature in delta is the range's times that scale.
  const double d = std::max(delta.norm(), kMinLinearisableDistanceM);
  const double slope = ranges() ? config_.sensor.slope(d, config_.path_loss, calibration()) : 1.0;
  if (ranges()) {
    so.mean *= slope;
    so.variance *= slope * slope;
  }
  if (!ekf_.estimates_calibration()) return so;
  const std::array<double, 2> g = config_.sensor.calibration_gradient_slope(d);
  return second_order_terms(slope * measurement_hessian(domain(), delta, path_loss), delta / d,
                            Eigen::Vector2d(g[0], g[1]), ekf_.relative_cov(id), ekf_.relative_calibration_cov(id),
                            ekf_.calibration_cov());
}

void RangeOnlySlam::fill_range_update(ScalarMeasurement& m, double z, const MeasurementPrediction& pred,
                                      const SecondOrderTerms& so, double& independent_variance) const {
  // h = (1 + s) d + b: the geometry's Jacobian scaled by 1 + s, and d, 1 on the calibration states. Sigma at
  // the predicted distance, as in the range domain.
  const ranging::SensorCalibration cal = calibration();
  const double d = std::max(pred.distance_m, kMinLinearisableDistanceM);
  const double slope = config_.sensor.slope(d, config_.path_loss, cal);
  m.d_robot = pred.d_robot * slope;
  m.d_mote = pred.d_mote * slope;
  m.d_calibration = config_.sensor.calibration_gradient(d, config_.path_loss);
  m.innovation = z - (config_.sensor.expected(d, config_.path_loss, cal) + so.mean);
  const double s = range_sigma(d);
  m.variance = s * s + so.variance;
  independent_variance = m.variance;
}

void RangeOnlySlam::reinitialise(std::uint16_t id, common::Time time) {
  ekf_.remove_mote(id);
  pose_monitor_.forget(id);
  Book& book = book_[id];
  book.init_time.reset();
  book.monitor.reset();
  ++book.reinitialisations;
  if (book.evidence) {
    // All the mote's packets are in its grid: the new cloud starts from them.
    Pending& pend = pending_[id];
    pend.pf = std::move(book.evidence);
    pend.pf->restart(rng_);
    book.recent.clear();
    if (pend.pf->converged()) {
      const ClusterEstimate e = pend.pf->estimate();
      join(id, e.mean, e.cov, time, {e.shadowing_mean, e.shadowing_var, e.shadowing_cross}, true);
    }
    return;
  }
  const InformationWindow<RingMeasurement> recent = std::move(book.recent);
  book.recent.clear();
  book.heard.clear();  // the next join's calibration Jacobian is fitted to the packets of the new initialiser
  // The window's packets are the evidence against the old estimate: the new initialiser starts from them
  // (the robot positions they were heard from are the EKF's of the time).
  for (const RingMeasurement& m : recent) {
    feed_initialiser(id, m, time);
    if (ekf_.has_mote(id)) break;
  }
}

void RangeOnlySlam::feed_initialiser(std::uint16_t id, const RingMeasurement& m, common::Time time) {
  Pending& pend = pending_[id];
  if (config_.init == InitMethod::kParticleFilter) {
    if (!pend.pf) {
      RingParticleFilterConfig pf = config_.particle_filter;
      pf.track_shadowing = tracks_shadowing(config_);
      pf.independent_noise_db = config_.independent_noise_db;
      pf.ranges_measured = ranges();
      if (ranges()) pf.outlier_probability = config_.sensor.outlier_probability;
      // Eq. (1) as calibrated so far (A's offset; n_p's enters the EKF only).
      ranging::PathLossModel path_loss = config_.path_loss;
      if (!ranges()) path_loss.a_dbm += calibration().a_offset_db;
      pend.pf = std::make_unique<RingParticleFilter>(pf, bounds_of(id), domain(), path_loss, table_,
                                                     config_.sigma_db,
                                                     ranges() ? ranging::WallLossModel{} : config_.walls);
    }
    pend.pf->update(m, rng_);
    if (!pend.pf->converged()) return;
    // The cloud is in the world frame but was measured from the robot: join as robot + offset, with the
    // cloud's covariance as the offset's. P_mm = P_pp + cov_pf is conservative (the robot uncertainty
    // already widened the weights), which we prefer to an overconfident first estimate.
    const ClusterEstimate e = pend.pf->estimate();
    join(id, e.mean, e.cov, time, {e.shadowing_mean, e.shadowing_var, e.shadowing_cross}, true);
  } else {
    if (!pend.tri) pend.tri = std::make_unique<TrilaterationInitialiser>(config_.trilateration);
    const double r = ranges() ? m.range_m : config_.path_loss.range_from_dbm(m.rssi_dbm);
    pend.tri->add(m.robot_xy, r, range_sigma(r) * std::sqrt(m.noise_variance_scale));
    if (!pend.tri->ready()) return;
    const auto fix = pend.tri->solve();
    // Degenerate geometry, or a fix outside the environment (near-collinear positions put the least-squares
    // solution anywhere along the line of ambiguity): keep collecting and retry on the next range. Without
    // this the baseline would be a straw man that places motes kilometres away.
    if (!fix || !bounds_of(id).contains(fix->mean.x(), fix->mean.y())) return;
    join(id, fix->mean, fix->cov, time, {}, true);
  }
}

EnvironmentBounds RangeOnlySlam::bounds_of(std::uint16_t id) const {
  EnvironmentBounds bounds = config_.bounds;
  if (const auto it = book_.find(id); it != book_.end())
    bounds.excluded.insert(bounds.excluded.end(), it->second.excluded.begin(), it->second.excluded.end());
  return bounds;
}

bool RangeOnlySlam::exclude(const MoteExclusion& e) {
  const auto it = book_.find(e.mote_id);
  if (it == book_.end() || !std::isfinite(e.x_m) || !std::isfinite(e.y_m) || !std::isfinite(e.radius_m) ||
      !(e.radius_m > 0.0))
    return false;
  const ExcludedDisc disc{e.x_m, e.y_m, e.radius_m};
  EnvironmentBounds after = bounds_of(e.mote_id);
  after.excluded.push_back(disc);
  if (after.free_area() < kMinFreeShare * after.area()) return false;
  it->second.excluded.push_back(disc);
  if (it->second.evidence) it->second.evidence->exclude(disc, rng_);
  if (ekf_.has_mote(e.mote_id)) {
    const Eigen::Vector2d m = ekf_.mote_mean(e.mote_id);
    if (disc.contains(m.x(), m.y())) reinitialise(e.mote_id, e.time);
    return true;
  }
  const auto pend = pending_.find(e.mote_id);
  if (pend != pending_.end() && pend->second.pf) {
    pend->second.pf->exclude(disc, rng_);
    if (pend->second.pf->converged()) {
      const ClusterEstimate c = pend->second.pf->estimate();  // join() drops the filter
      join(e.mote_id, c.mean, c.cov, e.time, {c.shadowing_mean, c.shadowing_var, c.shadowing_cross},
           true);
    }
  }
  return true;
}

bool RangeOnlySlam::observe_fix(const CameraFix& fix) {
  const std::uint16_t id = fix.mote_id;
  if (book_.count(id) == 0) return false;
  if (!std::isfinite(fix.range_m) || !std::isfinite(fix.bearing_rad) || fix.range_m < kMinLinearisableDistanceM ||
      !(fix.sigma_range_m > 0.0) || !(fix.sigma_bearing_rad > 0.0))
    return false;
  if (relocaliser_) {
    // A fix from a pose that is wrong would place the mote wrong; of a placed mote, it weighs the pose search.
    if (const std::optional<PlacedMote> mote = placed(id)) {
      relocaliser_->observe_pose(id, [&](const common::Pose2D& at) { return fix_log_likelihood(fix, *mote, at); },
                                 *relocalisation_rng_);
      relocalise_if_found(fix.time);
    }
    return false;
  }
  const common::Pose2D p = ekf_.pose();
  if (!ekf_.has_mote(id)) {
    // Join as robot + offset (EkfSlam::add_mote). The offset's direction depends on the heading, which
    // add_mote treats as independent: its uncertainty is added across the line of sight instead.
    const double a = p.theta + fix.bearing_rad;
    const Eigen::Vector2d u(std::cos(a), std::sin(a)), n(-u.y(), u.x());
    const double across =
        fix.range_m * fix.range_m * (fix.sigma_bearing_rad * fix.sigma_bearing_rad + ekf_.pose_cov()(2, 2));
    const Eigen::Matrix2d offset_cov =
        fix.sigma_range_m * fix.sigma_range_m * u * u.transpose() + across * n * n.transpose();
    pending_.erase(id);  // the camera placed it: no radio evidence to overrule that (rival_margin)
    join(id, ekf_.robot_xy() + fix.range_m * u, offset_cov, fix.time);
    return true;
  }
  // The radio innovations so far were taken against the estimate the fix is about to move.
  Book& book = book_[id];
  if (book.monitor) book.monitor->clear();
  book.recent.clear();
  book.evidence.reset();
  const MeasurementPrediction range = predict_range(ekf_.robot_xy(), ekf_.mote_mean(id));
  if (range.distance_m < kMinLinearisableDistanceM) return false;
  ScalarMeasurement r;
  r.innovation = fix.range_m - range.h;
  r.variance = fix.sigma_range_m * fix.sigma_range_m;
  r.d_robot = range.d_robot;
  r.d_mote = range.d_mote;
  ekf_.update(id, r, 0.0);
  // Bearing, relinearised after the range update.
  const MeasurementPrediction bearing = predict_bearing(ekf_.robot_xy(), ekf_.pose().theta, ekf_.mote_mean(id));
  if (bearing.distance_m < kMinLinearisableDistanceM) return true;
  ScalarMeasurement b;
  b.innovation = common::wrap_angle(fix.bearing_rad - bearing.h);
  b.variance = fix.sigma_bearing_rad * fix.sigma_bearing_rad;
  b.d_robot = bearing.d_robot;
  b.d_mote = bearing.d_mote;
  b.d_theta = bearing.d_theta;
  ekf_.update(id, b, 0.0);
  return true;
}

bool RangeOnlySlam::observe_heading(const HeadingFix& fix) {
  if (!std::isfinite(fix.heading_rad) || !(fix.sigma_rad > 0.0) || !std::isfinite(fix.sigma_rad)) return false;
  if (relocaliser_) {
    relocaliser_->observe_heading(fix.heading_rad, fix.sigma_rad, *relocalisation_rng_);
    relocalise_if_found(fix.time);
    return false;
  }
  const double innovation = common::wrap_angle(fix.heading_rad - ekf_.pose().theta);
  const double variance = fix.sigma_rad * fix.sigma_rad;
  if (ekf_.update_heading(innovation, variance, config_.gate_nis).applied) {
    refused_headings_.clear();
    return true;
  }
  // Refused fixes that agree with each other and not with the estimate (RelocalisationConfig::heading_reset_*).
  const RelocalisationConfig& r = config_.relocalisation;
  if (r.heading_reset_fixes == 0 || std::abs(innovation) < r.heading_reset_min_rad) {
    refused_headings_.clear();
    return false;
  }
  refused_headings_.push_back(innovation);
  if (refused_headings_.size() > static_cast<std::size_t>(r.heading_reset_fixes)) refused_headings_.pop_front();
  if (refused_headings_.size() < static_cast<std::size_t>(r.heading_reset_fixes)) return false;
  const auto [lo, hi] = std::minmax_element(refused_headings_.begin(), refused_headings_.end());
  if (*hi - *lo > r.heading_reset_agreement_rad || (*lo < 0.0) != (*hi < 0.0)) return false;
  refused_headings_.clear();
  ekf_.inflate_heading_variance(innovation * innovation);
  ++heading_resets_;
  return ekf_.update_heading(innovation, variance, 0.0).applied;
}

std::optional<MoteEstimate> RangeOnlySlam::mote(std::uint16_t id) const {
  const auto b = book_.find(id);
  if (b == book_.end()) return std::nullopt;
  MoteEstimate e;
  e.id = id;
  e.observations = b->second.observations;
  e.rejected = b->second.rejected;
  e.reinitialisations = b->second.reinitialisations;
  e.init_time = b->second.init_time;
  if (ekf_.has_mote(id)) {
    e.initialised = true;
    e.mean = ekf_.mote_mean(id);
    e.cov = ekf_.mote_cov(id);
    return e;
  }
  const auto p = pending_.find(id);
  if (p != pending_.end() && p->second.pf && p->second.pf->updates() > 0) {
    const ClusterEstimate& pf = p->second.pf->estimate();
    const ClusterEstimate mode = config_.pending_from_grid ? p->second.pf->posterior_mode() : pf;
    e.mean = mode.mean;
    e.cov = mode.cov;
  } else {
    // Trilateration has no estimate before three positions: report "somewhere", flagged uninitialised.
    e.mean = ekf_.robot_xy();
    e.cov = Eigen::Matrix2d::Identity() * 1e6;
  }
  return e;
}

std::vector<MoteEstimate> RangeOnlySlam::motes() const {
  std::vector<MoteEstimate> out;
  for (const auto& [id, book] : book_) out.push_back(*mote(id));
  return out;
}

std::vector<ParticleCloud> RangeOnlySlam::particle_clouds() const {
  std::vector<ParticleCloud> out;
  for (const auto& [id, pend] : pending_)
    if (pend.pf && pend.pf->updates() > 0) out.push_back({id, pend.pf->particles()});
  return out;
}

}  // namespace smartobj::core::slam

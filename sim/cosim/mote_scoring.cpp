#include "sim/cosim/mote_scoring.hpp"

#include <cmath>
#include <limits>

#include "sim/cosim/robot_setup.hpp"
#include "sim/radio/ranging_radio.hpp"
#include "sim/scoring/consistency.hpp"
#include "sim/scoring/crlb.hpp"

namespace smartobj::sim::cosim {

MoteScoring::MoteScoring(const scenario::Scenario& s)
    : sigma_db_(s.radio.channel.shadowing_sigma_db),
      n_p_(s.radio.channel.path_loss_exponent),
      decorrelation_m_(s.radio.channel.decorrelation_distance_m),
      wheels_(true_wheel_noise(s.robot)),
      true_bias_(core::slam::odometry_bias_of(s.robot.odometry_error.left_radius_scale,
                                              s.robot.odometry_error.right_radius_scale,
                                              s.robot.odometry_error.wheel_base_scale, s.robot.wheel_base_m)),
      sensor_(s.slam.sensor),
      path_loss_(s.slam.path_loss) {
  for (const auto& o : s.objects)
    if (o.is_smart()) truth_[*o.mote_id] = {o.name, {o.pose.x, o.pose.y}, {}};
}

void MoteScoring::record_measurement(std::uint16_t mote_id, const core::common::Point2D& robot_mote_truth) {
  if (auto it = truth_.find(mote_id); it != truth_.end()) it->second.measured_from.push_back(robot_mote_truth);
}

void MoteScoring::move_mote(std::uint16_t mote_id, const core::common::Point2D& xy) {
  const auto it = truth_.find(mote_id);
  if (it == truth_.end()) return;
  it->second.xy = xy;
  it->second.measured_from.clear();
  it->second.moved = true;
}

namespace {
nlohmann::ordered_json xy(double x, double y) { return nlohmann::ordered_json::array({x, y}); }
nlohmann::ordered_json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; }
}  // namespace

std::map<std::uint16_t, double> MoteScoring::slam_bounds(const core::slam::ReplayLog& log) const {
  scoring::SlamBoundModel model;
  model.wheels = wheels_;
  model.sigma_db = sigma_db_;
  model.n_p = n_p_;
  model.decorrelation_m = decorrelation_m_;
  std::map<std::uint16_t, double> bounds = scoring::slam_crlb_rms(log, model);
  for (const auto& [id, t] : truth_)
    if (t.moved) bounds.erase(id);
  return bounds;
}

nlohmann::ordered_json MoteScoring::motes_json(const core::slam::RangeOnlySlam& slam,
                                               const std::map<std::uint16_t, double>& slam_bounds) const {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& [id, t] : truth_) {
    nlohmann::ordered_json m;
    m["id"] = id;
    m["name"] = t.name;
    m["true_xy"] = xy(t.xy.x, t.xy.y);
    const auto est = slam.mote(id);
    const bool in_map = est && est->initialised;
    m["est_xy"] = in_map ? xy(est->mean.x(), est->mean.y()) : nlohmann::ordered_json(nullptr);
    m["error_m"] = in_map ? nlohmann::ordered_json(scoring::position_error(est->mean, t.xy)) : nullptr;
    m["init_time_s"] = in_map && est->init_time ? nlohmann::ordered_json(est->init_time->seconds()) : nullptr;
    // The bound for the positions the robot actually heard this mote from; the shadowing sigma is the
    // channel's true one, so the bound does not depend on what the filter assumes.
    m["crlb_m"] = sigma_db_ > 0 ? finite_or_null(scoring::rss_crlb_rms(t.measured_from, t.xy, sigma_db_, n_p_))
                                : nlohmann::ordered_json(nullptr);
    const auto bound = slam_bounds.find(id);
    m["crlb_slam_m"] = bound != slam_bounds.end() ? finite_or_null(bound->second) : nlohmann::ordered_json(nullptr);
    m["observations"] = est ? est->observations : 0;
    m["reinitialisations"] = est ? est->reinitialisations : 0;
    m["nees"] = in_map ? finite_or_null(scoring::position_nees(est->mean, t.xy, est->cov)) : nullptr;
    list.push_back(std::move(m));
  }
  return list;
}

nlohmann::ordered_json MoteScoring::summary_json(const core::slam::RangeOnlySlam& slam,
                                                 const core::common::Pose2D& robot_truth,
                                                 const radio::Medium& medium) const {
  std::vector<double> errors, nees;
  std::size_t initialised = 0, heard = 0;
  for (const auto& [id, t] : truth_) {
    const auto est = slam.mote(id);
    heard += est.has_value();
    if (!est || !est->initialised) continue;
    ++initialised;
    errors.push_back(scoring::position_error(est->mean, t.xy));
    nees.push_back(scoring::position_nees(est->mean, t.xy, est->cov));
  }
  nlohmann::ordered_json s;
  s["motes_heard"] = heard;
  s["motes_initialised"] = initialised;
  s["mote_mean_error_m"] = errors.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(scoring::mean(errors));
  s["mote_rms_error_m"] = errors.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(scoring::rms(errors));
  s["mote_mean_nees"] = nees.empty() ? nlohmann::ordered_json(nullptr) : finite_or_null(scoring::mean(nees));
  const auto pose = slam.pose();
  s["robot_final_error_m"] = std::hypot(pose.x - robot_truth.x, pose.y - robot_truth.y);
  s["robot_final_nees"] = finite_or_null(scoring::pose_nees(pose, robot_truth, slam.pose_cov()));
  const core::slam::OdometryBiasEstimate bias = slam.odometry_bias();
  if (bias.curvature_sigma_rad_per_m > 0.0 || bias.turn_scale_sigma > 0.0) {
    nlohmann::ordered_json b;
    if (bias.curvature_sigma_rad_per_m > 0.0) {
      b["curvature_rad_per_m"] = bias.mean.curvature_rad_per_m;
      b["curvature_sigma_rad_per_m"] = bias.curvature_sigma_rad_per_m;
      b["true_curvature_rad_per_m"] = true_bias_.curvature_rad_per_m;
    }
    if (bias.turn_scale_sigma > 0.0) {
      b["turn_scale"] = bias.mean.turn_scale;
      b["turn_scale_sigma"] = bias.turn_scale_sigma;
      b["true_turn_scale"] = true_bias_.turn_scale;
    }
    s["odometry_bias"] = std::move(b);
  }
  const core::slam::SensorCalibrationEstimate cal = slam.calibration_estimate();
  if (cal.first_sigma > 0.0 || cal.second_sigma > 0.0) {
    // One estimate for all the motes: its truth is the mean over the motes heard of each link's (what the
    // filter's two calibration states would be on that link alone, sensor_calibration.hpp).
    const bool ranges = slam.config().sensor.measures_range();
    const radio::RadioConfig& r = medium.config();
    std::array<double, 2> truth{0.0, 0.0};
    for (const auto& [id, t] : truth_) {
      if (!slam.mote(id)) continue;
      std::array<double, 2> link{0.0, 0.0};
      if (ranges) {
        const radio::RangingRadio* ranging = medium.ranging();
        link = {ranging ? ranging->link_scale(kRobotMoteAddress, id) - sensor_.scale : -sensor_.scale,
                ranging ? ranging->link_bias_m(kRobotMoteAddress, id) - sensor_.bias_m : -sensor_.bias_m};
      } else {
        link = {r.channel.reference_power_dbm + r.phy.tx_power_dbm + medium.device_gain_db(kRobotMoteAddress) +
                    medium.device_gain_db(id) - path_loss_.a_dbm,
                r.channel.path_loss_exponent - path_loss_.n_p};
      }
      for (int k = 0; k < 2; ++k) truth[k] += link[k] / static_cast<double>(heard);
    }
    nlohmann::ordered_json c;
    const std::array<const char*, 2> names = ranges ? std::array<const char*, 2>{"range_scale", "range_bias_m"}
                                                    : std::array<const char*, 2>{"a_offset_db", "n_p_offset"};
    const std::array<double, 2> mean{cal.first, cal.second}, sigma{cal.first_sigma, cal.second_sigma};
    for (int k = 0; k < 2; ++k) {
      if (!(sigma[k] > 0.0)) continue;
      c[names[k]] = mean[k];
      c[std::string(names[k]) + "_sigma"] = sigma[k];
      c[std::string("true_") + names[k]] = truth[k];
    }
    s["sensor_calibration"] = std::move(c);
  }
  return s;
}

std::vector<output::MoteEstimateMark> MoteScoring::map_marks(const core::slam::RangeOnlySlam& slam) const {
  std::vector<output::MoteEstimateMark> marks;
  for (const auto& e : slam.motes()) {
    if (!e.initialised) continue;
    marks.push_back({std::to_string(e.id), {e.mean.x(), e.mean.y()}, e.cov(0, 0), e.cov(0, 1), e.cov(1, 1)});
  }
  return marks;
}

}  // namespace smartobj::sim::cosim

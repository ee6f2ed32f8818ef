#include "core/slam/replay_assumptions.hpp"

#include <cmath>
#include <cstdio>

#include "core/common/config_text.hpp"
#include "core/slam/inferred_bounds.hpp"

namespace smartobj::core::slam {

namespace {

std::string format(const char* pattern, double a, double b = 0, double c = 0, double d = 0) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b, c, d);
  return text;
}

}  // namespace

ReplayAssumptions complete_replay_config(const ReplayLog& log, RangeOnlySlamConfig& config) {
  ReplayAssumptions a;
  if (!log.find_meta("bounds_m")) {
    a.bounds_inferred = true;
    if (const auto inferred = infer_bounds(log, config)) {
      const auto& b = *inferred;
      for (double v : {b.min_x, b.min_y, b.max_x, b.max_y})
        if (!(std::abs(v) <= kMaxBoundsCoordinateM))  // NaN included
          throw ReplayLogError(log.source + ": the motes' box inferred from the data reaches " + format("%.3g", v) +
                               " m, beyond the largest supported coordinate (" + format("%.0f", kMaxBoundsCoordinateM) +
                               " m): give meta bounds_m");
      config.bounds = b;
    } else {
      a.bounds_unknown = true;
    }
  }
  if (log.find_meta("start_pose")) a.start = StartPoseSource::kLog;
  else a.start = log.truth_poses.empty() ? StartPoseSource::kOrigin : StartPoseSource::kFirstTruthPose;
  const auto keys = config::field_keys(RangeOnlySlamConfig{});
  a.settings_total = keys.size();
  for (const auto& k : keys) a.settings_given += log.find_meta(k) ? 1 : 0;
  return a;
}

std::vector<std::string> describe_assumptions(const ReplayAssumptions& a, const RangeOnlySlamConfig& c) {
  std::vector<std::string> lines;
  const SensorCalibrationPrior& p = c.self_calibration;
  auto estimated = [](const char* what, double sigma) {
    return sigma > 0.0 ? std::string("; ") + what + format(" estimated (prior sigma %g)", sigma) : std::string();
  };
  if (c.sensor.kind == ranging::RangeSensorKind::kRssi)
    lines.push_back(format("sensor: RSSI, log-normal shadowing (eq. 1: A %.1f dBm at d0 %.3f m, n_p %.2f, sigma %.1f dB)",
                           c.path_loss.a_dbm, c.path_loss.d0_m, c.path_loss.n_p, c.sigma_db) +
                    (c.calibration ? "; range sigma from the log's calibration table" : "") +
                    (c.domain == MeasurementDomain::kDb ? estimated("A", p.a_dbm_sigma) + estimated("n_p", p.n_p_sigma) : ""));
  else
    lines.push_back((c.sensor.kind == ranging::RangeSensorKind::kTable
                         ? std::string("sensor: range in metres, sigma from the log's calibration table")
                         : format("sensor: range in metres, Gaussian sigma %.3f m + %.4f per m", c.sensor.sigma_m,
                                  c.sensor.sigma_per_m)) +
                    format(", outliers %.0f %%, nominal scale %+.4f, bias %+.3f m", 100.0 * c.sensor.outlier_probability,
                           c.sensor.scale, c.sensor.bias_m) +
                    estimated("scale", p.range_scale_sigma) + estimated("bias", p.range_bias_sigma_m));
  const char* start = a.start == StartPoseSource::kLog              ? "the log's start_pose"
                      : a.start == StartPoseSource::kFirstTruthPose ? "the first truth_pose (no start_pose)"
                                                                    : "(0, 0, 0) (no start_pose, no truth_pose)";
  lines.push_back(format("map frame: origin at (%.2f, %.2f) m, heading %.3f rad, from ", c.initial_pose.x,
                         c.initial_pose.y, c.initial_pose.theta) +
                  start);
  lines.push_back(std::to_string(a.settings_given) + " of " + std::to_string(a.settings_total) +
                  " filter settings from the log, the rest at their defaults (core/slam/REPLAY_FORMAT.md)");
  const std::string box = format("[%.1f, %.1f] x [%.1f, %.1f] m", c.bounds.min_x, c.bounds.max_x, c.bounds.min_y,
                                 c.bounds.max_y);
  if (a.bounds_unknown)
    lines.push_back("warning: no meta bounds_m and no data to infer it from: the motes' box is the default " + box);
  else if (a.bounds_inferred)
    lines.push_back("warning: no meta bounds_m: the motes' box is inferred from the data as " + box +
                    " (the dead-reckoned path widened by each mote's shortest range); give bounds_m to set it");
  else
    lines.push_back("motes' box: " + box + " (the log's bounds_m)");
  return lines;
}

}  // namespace smartobj::core::slam

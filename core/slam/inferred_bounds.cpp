#include "core/slam/inferred_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/slam/motion_model.hpp"

namespace smartobj::core::slam {

namespace {

constexpr double kDriftMarginM = 1.0;
constexpr double kShadowingSigmas = 3.0;

struct Nearest {
  double range_m;
  double x, y;  // the dead-reckoned robot position it was measured at
};

}  // namespace

std::optional<EnvironmentBounds> infer_bounds(const ReplayLog& log, const RangeOnlySlamConfig& config) {
  common::Pose2D pose = config.initial_pose;
  double min_x = pose.x, min_y = pose.y, max_x = pose.x, max_y = pose.y;
  bool any = false;
  std::map<std::uint16_t, Nearest> nearest;
  auto heard = [&](std::uint16_t id, double range_m) {
    any = true;
    const auto it = nearest.find(id);
    if (it == nearest.end() || range_m < it->second.range_m) nearest[id] = {range_m, pose.x, pose.y};
  };
  for (const ReplayEvent& e : log.events) {
    if (const auto* u = std::get_if<ports::OdometryIncrement>(&e)) {
      pose = apply_odometry(pose, u->delta_distance_m, u->delta_theta_rad);
      min_x = std::min(min_x, pose.x), max_x = std::max(max_x, pose.x);
      min_y = std::min(min_y, pose.y), max_y = std::max(max_y, pose.y);
      any = true;
    } else if (const auto* o = std::get_if<RangeObservation>(&e)) {
      if (!config.sensor.measures_range()) heard(o->mote_id, config.path_loss.range_from_dbm(o->rssi_dbm));
      else if (o->range_m) heard(o->mote_id, *o->range_m);
    } else if (const auto* r = std::get_if<RangeRecord>(&e)) {
      heard(r->mote_id, r->range_m);
    }
  }
  if (!any) return std::nullopt;
  const double factor = std::exp(kShadowingSigmas * config.sigma_db * std::log(10.0) / (10.0 * config.path_loss.n_p));
  // A range sensor's reading is the distance scaled and offset by errors the prior bounds, plus its noise.
  auto reach_of = [&](double r) {
    if (!config.sensor.measures_range()) return r * factor;
    const ranging::RangeSensorModel& s = config.sensor;
    const SensorCalibrationPrior& p = config.self_calibration;
    const double low_scale = std::max(1.0 + s.scale - kShadowingSigmas * p.range_scale_sigma, 0.5);
    const double sigma = s.kind == ranging::RangeSensorKind::kTable && config.calibration ? config.calibration->sigma_at(r)
                                                                                        : s.sigma_m + s.sigma_per_m * r;
    return std::max(r - s.bias_m + kShadowingSigmas * (p.range_bias_sigma_m + sigma), 0.0) / low_scale;
  };
  for (const auto& [id, n] : nearest) {
    const double reach = reach_of(n.range_m);
    min_x = std::min(min_x, n.x - reach), max_x = std::max(max_x, n.x + reach);
    min_y = std::min(min_y, n.y - reach), max_y = std::max(max_y, n.y + reach);
  }
  return EnvironmentBounds(min_x - kDriftMarginM, min_y - kDriftMarginM, max_x + kDriftMarginM, max_y + kDriftMarginM);
}

}  // namespace smartobj::core::slam

#include "sim/cosim/slam_records.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "core/ranging/calibration_table.hpp"
#include "core/slam/replay_run.hpp"

namespace smartobj::sim::cosim {

namespace {

std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

double number_meta(const std::string& key, const std::string& value) {
  double v = 0;
  const auto r = std::from_chars(value.data(), value.data() + value.size(), v);
  if (r.ec != std::errc() || r.ptr != value.data() + value.size())
    throw core::slam::ReplayLogError("meta " + key + ": expected a number, got '" + value + "'");
  return v;
}

}  // namespace

std::string motes_csv(const std::vector<core::slam::MoteEstimate>& motes) {
  std::string out = "id,initialized,init_time_s,x_m,y_m,cov_xx,cov_xy,cov_yy,observations,rejected,reinitialisations\n";
  for (const auto& m : motes) {
    out += std::to_string(m.id) + "," + (m.initialized ? "1" : "0") + "," +
           (m.init_time ? exact(m.init_time->seconds()) : "") + "," + exact(m.mean.x()) + "," + exact(m.mean.y()) + "," +
           exact(m.cov(0, 0)) + "," + exact(m.cov(0, 1)) + "," + exact(m.cov(1, 1)) + "," +
           std::to_string(m.observations) + "," + std::to_string(m.rejected) + "," +
           std::to_string(m.reinitialisations) + "\n";
  }
  return out;
}

void add_slam_meta(core::slam::ReplayLog& log, const core::slam::RangeOnlySlamConfig& c, std::uint64_t seed) {
  auto meta = [&](const std::string& k, const std::string& v) { log.meta.emplace_back(k, v); };
  meta("seed", std::to_string(seed));
  meta("sigma_db", exact(c.sigma_db));
  meta("bounds_m", exact(c.bounds.min_x) + "," + exact(c.bounds.min_y) + "," + exact(c.bounds.max_x) + "," +
                       exact(c.bounds.max_y));
  meta("init", core::slam::to_string(c.init));
  meta("domain", c.domain == core::slam::MeasurementDomain::kDb ? "db" : "range");
  meta("median_window", std::to_string(c.median_window));
  meta("gate_nis", exact(c.gate_nis));
  meta("particles", std::to_string(c.particle_filter.num_particles));
  meta("rssi_offset_dbm", exact(c.path_loss.rssi_offset_dbm));
  meta("start_pose", exact(c.initial_pose.x) + "," + exact(c.initial_pose.y) + "," + exact(c.initial_pose.theta));
  if (c.shadowing_decorrelation_m > 0.0) meta("shadowing_decorrelation_m", exact(c.shadowing_decorrelation_m));
  if (c.track_shadowing) meta("track_shadowing", exact(c.independent_noise_db));
  meta("ambiguity_margin", exact(c.particle_filter.ambiguity_margin));
  meta("reinitialise", c.reinitialisation.enabled ? "1" : "0");
  meta("rival_margin", exact(c.rival_margin));
  meta("pending_from_grid", c.pending_estimate_from_grid ? "1" : "0");
  if (c.odometry_bias.curvature_sigma_rad_per_m > 0.0)
    meta("curvature_bias_sigma_rad_per_m", exact(c.odometry_bias.curvature_sigma_rad_per_m));
  if (c.odometry_bias.turn_scale_sigma > 0.0) meta("turn_scale_bias_sigma", exact(c.odometry_bias.turn_scale_sigma));
  if (!c.walls.empty()) {
    std::string walls;
    for (const auto& w : c.walls.walls())
      walls += (walls.empty() ? "" : ";") + exact(w.a.x()) + ":" + exact(w.a.y()) + ":" + exact(w.b.x()) + ":" +
               exact(w.b.y()) + ":" + exact(w.loss_db);
    meta("walls", walls);
  }
  if (c.calibration) {
    std::string rows;
    for (const auto& r : c.calibration->rows()) rows += (rows.empty() ? "" : ";") + exact(r.distance_m) + ":" + exact(r.sigma_m);
    meta("calibration", rows);
  }
}

namespace {
// "ax:ay:bx:by:loss_db;..." (add_slam_meta's format).
core::ranging::WallLossModel walls_from_meta(const std::string& v) {
  std::vector<core::ranging::AttenuatingWall> walls;
  std::stringstream ss(v);
  for (std::string item; std::getline(ss, item, ';');) {
    std::vector<double> f;
    std::stringstream is(item);
    for (std::string part; std::getline(is, part, ':');) f.push_back(number_meta("walls", part));
    if (f.size() != 5) throw core::slam::ReplayLogError("meta walls: expected 'ax:ay:bx:by:loss_db;...', got '" + item + "'");
    walls.push_back({Eigen::Vector2d(f[0], f[1]), Eigen::Vector2d(f[2], f[3]), f[4]});
  }
  try {
    return core::ranging::WallLossModel(std::move(walls));
  } catch (const std::invalid_argument& e) {
    throw core::slam::ReplayLogError(std::string("meta walls: ") + e.what());
  }
}
}  // namespace

core::slam::RangeOnlySlamConfig slam_config_from_meta(const core::slam::ReplayLog& log, std::uint64_t& seed) {
  core::slam::RangeOnlySlamConfig c;
  core::slam::apply_replay_meta(log, c);
  if (const auto* v = log.find_meta("seed")) seed = static_cast<std::uint64_t>(number_meta("seed", *v));
  if (const auto* v = log.find_meta("init")) {
    if (*v == core::slam::to_string(core::slam::InitMethod::kParticleFilter)) c.init = core::slam::InitMethod::kParticleFilter;
    else if (*v == core::slam::to_string(core::slam::InitMethod::kTrilateration)) c.init = core::slam::InitMethod::kTrilateration;
    else throw core::slam::ReplayLogError("meta init: unknown method '" + *v + "'");
  }
  if (const auto* v = log.find_meta("domain")) {
    if (*v == "db") c.domain = core::slam::MeasurementDomain::kDb;
    else if (*v == "range") c.domain = core::slam::MeasurementDomain::kRange;
    else throw core::slam::ReplayLogError("meta domain: expected 'db' or 'range', got '" + *v + "'");
  }
  if (const auto* v = log.find_meta("median_window")) c.median_window = static_cast<int>(number_meta("median_window", *v));
  if (const auto* v = log.find_meta("gate_nis")) c.gate_nis = number_meta("gate_nis", *v);
  if (const auto* v = log.find_meta("particles")) c.particle_filter.num_particles = static_cast<int>(number_meta("particles", *v));
  if (const auto* v = log.find_meta("rssi_offset_dbm")) c.path_loss.rssi_offset_dbm = number_meta("rssi_offset_dbm", *v);
  if (const auto* v = log.find_meta("start_pose")) {
    std::vector<double> p;
    std::stringstream ss(*v);
    for (std::string part; std::getline(ss, part, ',');) p.push_back(number_meta("start_pose", part));
    if (p.size() != 3) throw core::slam::ReplayLogError("meta start_pose: expected 'x,y,theta', got '" + *v + "'");
    c.initial_pose = {p[0], p[1], p[2]};
  } else if (!log.truth_poses.empty()) {
    c.initial_pose = log.truth_poses.front().pose;  // a recorded dataset: the map frame is the first true pose
  }
  if (const auto* v = log.find_meta("walls")) c.walls = walls_from_meta(*v);
  if (const auto* v = log.find_meta("shadowing_decorrelation_m")) {
    c.shadowing_decorrelation_m = number_meta("shadowing_decorrelation_m", *v);
    if (!(c.shadowing_decorrelation_m >= 0.0))
      throw core::slam::ReplayLogError("meta shadowing_decorrelation_m: expected a distance >= 0, got '" + *v + "'");
  }
  if (const auto* v = log.find_meta("track_shadowing")) {
    c.track_shadowing = true;
    c.independent_noise_db = number_meta("track_shadowing", *v);
    if (!(c.independent_noise_db >= 0.1 && c.independent_noise_db <= 30.0))
      throw core::slam::ReplayLogError("meta track_shadowing: expected the independent noise in dB, 0.1-30, got '" + *v + "'");
  }
  if (const auto* v = log.find_meta("ambiguity_margin")) {
    c.particle_filter.ambiguity_margin = number_meta("ambiguity_margin", *v);
    if (!(c.particle_filter.ambiguity_margin >= 0.0))
      throw core::slam::ReplayLogError("meta ambiguity_margin: expected a number >= 0, got '" + *v + "'");
  }
  for (auto [key, sigma] : {std::pair{"curvature_bias_sigma_rad_per_m", &c.odometry_bias.curvature_sigma_rad_per_m},
                            std::pair{"turn_scale_bias_sigma", &c.odometry_bias.turn_scale_sigma}}) {
    if (const auto* v = log.find_meta(key)) {
      *sigma = number_meta(key, *v);
      if (!(*sigma > 0.0) || !std::isfinite(*sigma))
        throw core::slam::ReplayLogError(std::string("meta ") + key + ": expected a sigma > 0, got '" + *v + "'");
    }
  }
  if (const auto* v = log.find_meta("reinitialise")) {
    if (*v != "0" && *v != "1") throw core::slam::ReplayLogError("meta reinitialise: expected 0 or 1, got '" + *v + "'");
    c.reinitialisation.enabled = *v == "1";
  }
  if (const auto* v = log.find_meta("rival_margin")) {
    c.rival_margin = number_meta("rival_margin", *v);
    if (!(c.rival_margin >= 0.0) || !std::isfinite(c.rival_margin))
      throw core::slam::ReplayLogError("meta rival_margin: expected a number >= 0, got '" + *v + "'");
  }
  if (const auto* v = log.find_meta("pending_from_grid")) {
    if (*v != "0" && *v != "1") throw core::slam::ReplayLogError("meta pending_from_grid: expected 0 or 1, got '" + *v + "'");
    c.pending_estimate_from_grid = *v == "1";
  }
  if (const auto* v = log.find_meta("calibration")) {
    std::vector<core::ranging::CalibrationRow> rows;
    std::stringstream ss(*v);
    for (std::string row; std::getline(ss, row, ';');) {
      const auto colon = row.find(':');
      if (colon == std::string::npos) throw core::slam::ReplayLogError("meta calibration: expected 'd:sigma;...'");
      rows.push_back({number_meta("calibration", row.substr(0, colon)), number_meta("calibration", row.substr(colon + 1))});
    }
    c.calibration = core::ranging::CalibrationTable::from_rows(std::move(rows), "meta calibration");
  }
  return c;
}

}  // namespace smartobj::sim::cosim

#include "core/slam/replay_meta.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <string_view>

#include "core/common/config_text.hpp"
#include "core/common/did_you_mean.hpp"
#include "core/common/quoted_value.hpp"
#include "core/ranging/calibration_table.hpp"

namespace smartobj::core::slam {

namespace {

using config::shortest;

// Version 1 logs named some settings as the scenario did then.
const std::map<std::string, std::string>& version1_renames() {
  static const std::map<std::string, std::string> renames{
      {"particles", "particle_filter.particles"},
      {"ambiguity_margin", "particle_filter.ambiguity_margin"},
      {"reinitialise", "reinitialisation.enabled"},
      {"curvature_bias_sigma_rad_per_m", "odometry_bias.curvature_sigma_rad_per_m"},
      {"turn_scale_bias_sigma", "odometry_bias.turn_scale_sigma"},
  };
  return renames;
}

const std::array<const char*, 6> kDataKeys{"seed", "bounds_m", "start_pose", "rssi_offset_dbm", "walls", "calibration"};

class MetaError {
 public:
  MetaError(const ReplayLog& log, const MetaRow& row) : log_(log), row_(row) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw ReplayLogError(log_.source + ":" + std::to_string(row_.line) + ": meta " + row_.key + ": " + what);
  }

 private:
  const ReplayLog& log_;
  const MetaRow& row_;
};

// "a,b,c" as finite numbers; `separator` splits.
std::vector<double> numbers(const MetaError& err, std::string_view text, char separator, const char* layout) {
  std::vector<double> out;
  while (true) {
    const auto c = text.find(separator);
    std::string_view f = text.substr(0, c);
    while (!f.empty() && f.front() == ' ') f.remove_prefix(1);
    while (!f.empty() && f.back() == ' ') f.remove_suffix(1);
    double v = 0.0;
    const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
    if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size() || !std::isfinite(v))
      err.fail(std::string("expected ") + layout + " as finite numbers, got " + core::common::quoted_value(f));
    out.push_back(v);
    if (c == std::string_view::npos) break;
    text.remove_prefix(c + 1);
  }
  return out;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> out;
  while (true) {
    const auto c = text.find(separator);
    out.push_back(text.substr(0, c));
    if (c == std::string_view::npos) break;
    text.remove_prefix(c + 1);
  }
  return out;
}

bool apply_setting(RangeOnlySlamConfig& config, const std::string& key, const std::string& value, const MetaError& err) {
  bool found = false;
  if (const auto error = config::set_field(config, key, value, found)) err.fail(*error);
  return found;
}

void apply_data(RangeOnlySlamConfig& config, const std::string& key, const std::string& value, const MetaError& err,
                std::optional<std::uint64_t>& seed) {
  if (key == "seed") {
    std::uint64_t v = 0;
    const auto r = std::from_chars(value.data(), value.data() + value.size(), v);
    if (value.empty() || r.ec != std::errc() || r.ptr != value.data() + value.size())
      err.fail("expected an integer in [0, 2^64), got " + core::common::quoted_value(value));
    seed = v;
  } else if (key == "bounds_m") {
    const auto n = numbers(err, value, ',', "'min_x,min_y,max_x,max_y'");
    if (n.size() != 4 || !(n[2] > n[0]) || !(n[3] > n[1]))
      err.fail("expected 'min_x,min_y,max_x,max_y' with max > min, got " + core::common::quoted_value(value));
    for (double v : n)
      if (std::abs(v) > kMaxBoundsCoordinateM)
        err.fail("a coordinate of " + shortest(v) + " m is beyond the largest supported, " +
                 shortest(kMaxBoundsCoordinateM) + " m");
    config.bounds = {n[0], n[1], n[2], n[3]};
  } else if (key == "start_pose") {
    const auto p = numbers(err, value, ',', "'x,y,theta'");
    if (p.size() != 3) err.fail("expected 'x,y,theta', got " + core::common::quoted_value(value));
    config.initial_pose = {p[0], p[1], p[2]};
  } else if (key == "rssi_offset_dbm") {
    const auto n = numbers(err, value, ',', "one number");
    if (n.size() != 1) err.fail("expected one number, got " + core::common::quoted_value(value));
    config.path_loss.rssi_offset_dbm = n[0];
  } else if (key == "walls") {
    std::vector<ranging::AttenuatingWall> walls;
    for (const auto item : split(value, ';')) {
      const auto f = numbers(err, item, ':', "'ax:ay:bx:by:loss_db;...'");
      if (f.size() != 5) err.fail("expected 'ax:ay:bx:by:loss_db;...', got " + core::common::quoted_value(item));
      walls.push_back({Eigen::Vector2d(f[0], f[1]), Eigen::Vector2d(f[2], f[3]), f[4]});
    }
    try {
      config.walls = ranging::WallLossModel(std::move(walls));
    } catch (const std::invalid_argument& e) {
      err.fail(e.what());
    }
  } else if (key == "calibration") {
    std::vector<ranging::CalibrationRow> rows;
    for (const auto row : split(value, ';')) {
      const auto f = numbers(err, row, ':', "'distance_m:sigma_m;...'");
      if (f.size() != 2) err.fail("expected 'distance_m:sigma_m;...', got " + core::common::quoted_value(row));
      rows.push_back({f[0], f[1]});
    }
    try {
      config.calibration = ranging::CalibrationTable::from_rows(std::move(rows), "meta calibration");
    } catch (const ranging::CalibrationError& e) {
      err.fail(e.what());
    }
  }
}

}  // namespace

std::vector<std::string> known_meta_keys() {
  std::vector<std::string> keys = config::field_keys(RangeOnlySlamConfig{});
  for (const char* k : kDataKeys) keys.emplace_back(k);
  for (const char* k : kDescriptiveMetaKeys) keys.emplace_back(k);
  return keys;
}

void write_slam_meta(ReplayLog& log, const RangeOnlySlamConfig& c, std::uint64_t seed) {
  auto meta = [&](const std::string& k, const std::string& v) { log.meta.push_back({k, v}); };
  meta("seed", std::to_string(seed));
  config::for_each_field(c, [&](const std::string& k, const auto& member, const config::Field&, const char*) {
    meta(k, config::to_text(member));
  });
  meta("rssi_offset_dbm", shortest(c.path_loss.rssi_offset_dbm));
  meta("start_pose", shortest(c.initial_pose.x) + "," + shortest(c.initial_pose.y) + "," + shortest(c.initial_pose.theta));
  meta("bounds_m", shortest(c.bounds.min_x) + "," + shortest(c.bounds.min_y) + "," + shortest(c.bounds.max_x) + "," +
                       shortest(c.bounds.max_y));
  if (!c.walls.empty()) {
    std::string walls;
    for (const auto& w : c.walls.walls())
      walls += (walls.empty() ? "" : ";") + shortest(w.a.x()) + ":" + shortest(w.a.y()) + ":" + shortest(w.b.x()) + ":" +
               shortest(w.b.y()) + ":" + shortest(w.loss_db);
    meta("walls", walls);
  }
  if (c.calibration) {
    std::string rows;
    for (const auto& r : c.calibration->rows())
      rows += (rows.empty() ? "" : ";") + shortest(r.distance_m) + ":" + shortest(r.sigma_m);
    meta("calibration", rows);
  }
}

std::optional<std::uint64_t> apply_replay_meta(const ReplayLog& log, RangeOnlySlamConfig& config) {
  std::optional<std::uint64_t> seed;
  bool start_given = false;
  const auto keys = known_meta_keys();
  std::vector<std::string> seen;
  for (const MetaRow& row : log.meta) {
    const MetaError err(log, row);
    if (std::find(seen.begin(), seen.end(), row.key) != seen.end()) err.fail("duplicate key");
    seen.push_back(row.key);
    std::string key = row.key;
    std::string value = row.value;
    if (log.version == 1) {
      if (const auto it = version1_renames().find(key); it != version1_renames().end()) key = it->second;
      if (key == "init" && value == "pf") value = "particle_filter";
      // Version 1 wrote `track_shadowing,<independent noise in dB>` when the shadowing was tracked.
      if (key == "track_shadowing") {
        apply_setting(config, "track_shadowing", "true", err);
        key = "independent_noise_db";
      }
    }
    if (std::find(kDescriptiveMetaKeys.begin(), kDescriptiveMetaKeys.end(), key) != kDescriptiveMetaKeys.end()) continue;
    if (std::find(kDataKeys.begin(), kDataKeys.end(), key) != kDataKeys.end()) {
      apply_data(config, key, value, err, seed);
      start_given = start_given || key == "start_pose";
      continue;
    }
    if (apply_setting(config, key, value, err)) continue;
    // Version 1 meta was free key/value: a key it does not know is the writer's own note.
    if (log.version == 1) continue;
    std::string message = "unknown key";
    // A setting named without its section ("particles" for "particle_filter.particles") is the likeliest slip.
    const auto in_section = std::find_if(keys.begin(), keys.end(), [&](const std::string& k) { return k.ends_with("." + key); });
    if (in_section != keys.end()) message += " (did you mean '" + *in_section + "'?)";
    else if (const auto near = common::closest_match(key, keys)) message += " (did you mean '" + *near + "'?)";
    else message += "; see core/slam/REPLAY_FORMAT.md for the known keys";
    err.fail(message);
  }
  if (!start_given && !log.truth_poses.empty()) config.initial_pose = log.truth_poses.front().pose;
  if (const auto problem = sensor_setup_problem(config)) {
    const auto kind = std::find_if(log.meta.begin(), log.meta.end(), [](const MetaRow& r) { return r.key == "sensor.kind"; });
    throw ReplayLogError(log.source + ":" + std::to_string(kind == log.meta.end() ? 0 : kind->line) + ": meta sensor.kind: " +
                         *problem + " (add a 'calibration' row: distance_m:sigma_m;...)");
  }
  return seed;
}

}  // namespace smartobj::core::slam

#include "core/slam/replay_run.hpp"

#include <charconv>
#include <cmath>
#include <string_view>

namespace smartobj::core::slam {
namespace {

std::vector<double> parse_numbers(const std::string& key, const std::string& value) {
  std::vector<double> out;
  std::string_view s(value);
  while (true) {
    const auto c = s.find(',');
    std::string_view f = s.substr(0, c);
    while (!f.empty() && f.front() == ' ') f.remove_prefix(1);
    while (!f.empty() && f.back() == ' ') f.remove_suffix(1);
    double v = 0.0;
    const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
    if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size() || !std::isfinite(v))
      throw ReplayLogError("meta " + key + ": expected numbers, got '" + value + "'");
    out.push_back(v);
    if (c == std::string_view::npos) break;
    s.remove_prefix(c + 1);
  }
  return out;
}

}  // namespace

void apply_replay_meta(const ReplayLog& log, RangeOnlySlamConfig& config) {
  if (const auto* v = log.find_meta("sigma_db")) {
    const auto n = parse_numbers("sigma_db", *v);
    if (n.size() != 1 || !(n[0] > 0.0)) throw ReplayLogError("meta sigma_db: expected one number > 0, got '" + *v + "'");
    config.sigma_db = n[0];
  }
  if (const auto* v = log.find_meta("bounds_m")) {
    const auto n = parse_numbers("bounds_m", *v);
    if (n.size() != 4 || !(n[2] > n[0]) || !(n[3] > n[1]))
      throw ReplayLogError("meta bounds_m: expected 'min_x,min_y,max_x,max_y' with max > min, got '" + *v + "'");
    config.bounds = {n[0], n[1], n[2], n[3]};
  }
}

ReplayResult run_replay(const ReplayLog& log, const RangeOnlySlamConfig& config, std::uint64_t seed) {
  RangeOnlySlam slam(config, common::Rng::stream(seed, "slam"));
  ReplayResult result;
  for (const auto& e : log.events) {
    if (const auto* u = std::get_if<ports::OdometryIncrement>(&e)) {
      slam.predict(*u);
      result.trajectory.push_back({u->time, slam.pose()});
    } else if (const auto* o = std::get_if<RangeObservation>(&e)) {
      slam.observe(*o);
    } else if (const auto* f = std::get_if<CameraFix>(&e)) {
      slam.observe_fix(*f);
    } else if (const auto* h = std::get_if<HeadingFix>(&e)) {
      slam.observe_heading(*h);
    } else if (const auto* x = std::get_if<MoteExclusion>(&e)) {
      slam.exclude(*x);
    } else {
      const auto& r = std::get<RangeRecord>(e);
      slam.observe({r.time, r.mote_id, config.path_loss.expected_dbm(r.range_m)});
    }
  }
  result.final_pose = slam.pose();
  result.final_pose_cov = slam.pose_cov();
  result.motes = slam.motes();
  return result;
}

}  // namespace smartobj::core::slam

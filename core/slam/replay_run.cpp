#include "core/slam/replay_run.hpp"

#include <string>

namespace smartobj::core::slam {
ReplayResult run_replay(const ReplayLog& log, const RangeOnlySlamConfig& config, std::uint64_t seed) {
  if (config.sensor.measures_range()) {
    // A range sensor reads range rows; power alone would leave it nothing to map with.
    for (const auto& e : log.events)
      if (const auto* o = std::get_if<RangeObservation>(&e); o && !o->range_m)
        throw ReplayLogError(log.source + ": sensor.kind " + ranging::to_string(config.sensor.kind) +
                             " reads range rows, and this log's packets are rssi rows (the first at time_ns " +
                             std::to_string(o->time.count_ns()) + "); give it sensor.kind rssi");
  }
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
      // A range sensor's filter reads the range as it is; the rssi filter reads it as the dBm eq. (1) expects.
      const auto& r = std::get<RangeRecord>(e);
      if (config.sensor.measures_range())
        slam.observe({r.time, r.mote_id, 0.0, r.range_m});
      else
        slam.observe({r.time, r.mote_id, config.path_loss.expected_dbm(r.range_m)});
    }
  }
  result.final_pose = slam.pose();
  result.final_pose_cov = slam.pose_cov();
  result.motes = slam.motes();
  return result;
}

}  // namespace smartobj::core::slam

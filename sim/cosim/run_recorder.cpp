#include "sim/cosim/run_recorder.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "core/slam/mote_table.hpp"
#include "core/slam/replay_meta.hpp"

namespace smartobj::sim::cosim {

using Category = scenario::EventCategory;

RunRecorder::RunRecorder(const scenario::Scenario& s, std::string program_version) : scenario_(s) {
  record_.scenario = &s;
  record_.program_version = std::move(program_version);
  // Outside the run directory, which does not exist yet (output::EventLog).
  record_.events = output::EventLog(s.run.outputs.events, s.run.outputs.events_compression,
                                    std::filesystem::temp_directory_path());
  for (const auto& o : s.objects)
    if (o.is_smart()) replay_.truth_motes[*o.mote_id] = {o.pose.x, o.pose.y};
}

void RunRecorder::sample(core::common::Time now, const core::common::Pose2D& truth, const core::common::Pose2D& odometry,
                         const core::common::Pose2D& slam, const core::robot::WaypointFollower& follower,
                         std::size_t route_size) {
  record_.truth.push_back({now, truth});
  replay_.truth_poses.push_back({now, truth});
  record_.odometry.push_back({now, odometry});
  slam_path_.push_back({now, slam});
  // One event per waypoint left behind since the last sample (a skip and a reach can fall in one), by the
  // follower's counts, the skips first: a skip gives up the target the follower had (with
  // max_stalls_per_waypoint 1 a reach can come first; the indices are then swapped).
  const std::size_t route_length = std::max<std::size_t>(route_size, 1);
  const bool logged = record_.events.wants(Category::kRobot);
  for (; waypoints_skipped_ < follower.skipped(); ++waypoints_skipped_, ++next_index_)
    if (logged)
      record_.events.add(now, Category::kRobot, "waypoint_skipped",
                         {{"index", next_index_ % route_length}, {"lap", follower.laps()}});
  for (; waypoints_reached_ < follower.reached(); ++waypoints_reached_, ++next_index_)
    if (logged)
      record_.events.add(now, Category::kRobot, "waypoint_reached",
                         {{"index", next_index_ % route_length}, {"lap", follower.laps()}});
}

void RunRecorder::count_contacts(core::common::Time now, std::uint64_t contact_count, const core::common::Pose2D& pose) {
  if (contact_count == contacts_seen_) return;
  contacts_seen_ = contact_count;
  if (record_.events.wants(Category::kRobot))
    record_.events.add(now, Category::kRobot, "collision", {{"x", pose.x}, {"y", pose.y}});
}

void RunRecorder::finish(const core::slam::RangeOnlySlam& slam) {
  record_.extra_files["slam.tum"] = core::io::to_tum(slam_path_);
  record_.extra_files["motes.csv"] = core::slam::motes_csv(slam.motes());
  replay_.meta.insert(replay_.meta.begin(), {"source", "smartobj run " + scenario_.name});
  core::slam::write_slam_meta(replay_, slam.config(), scenario_.run.seed);
  std::ostringstream text;
  core::slam::write_replay_log(text, replay_);
  record_.extra_files["replay.csv"] = text.str();
}

}  // namespace smartobj::sim::cosim

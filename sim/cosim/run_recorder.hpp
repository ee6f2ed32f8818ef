#pragma once
// What a run records as it goes, apart from its scores and pictures: the event log, the true, dead-reckoning
// and SLAM trajectories sampled every 100 ms, the waypoints reached, the collisions, and SLAM's exact input
// sequence with the truth beside it (replay.csv, for `smartobj replay`).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/common/pose2d.hpp"
#include "core/common/time.hpp"
#include "core/robot/waypoint_follower.hpp"
#include "core/slam/range_only_slam.hpp"
#include "core/slam/replay_log.hpp"
#include "sim/output/run_record.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::cosim {

class RunRecorder {
 public:
  // `scenario` must outlive the recorder (the record points to it).
  RunRecorder(const scenario::Scenario& scenario, std::string program_version);

  output::EventLog& events() { return record_.events; }
  output::RunRecord& record() { return record_; }
  const output::RunRecord& record() const { return record_; }
  const core::io::Trajectory& slam_path() const { return slam_path_; }
  // SLAM's input sequence so far, with the true robot poses and the true mote positions.
  const core::slam::ReplayLog& replay() const { return replay_; }
  std::size_t waypoints_reached() const { return waypoints_reached_; }

  // One input SLAM took, in the order it took them.
  void slam_input(core::slam::ReplayEvent input) { replay_.events.push_back(std::move(input)); }
  // The trajectories at `now`, and a waypoint_reached event when the follower's target has moved on.
  void sample(core::common::Time now, const core::common::Pose2D& truth, const core::common::Pose2D& odometry,
              const core::common::Pose2D& slam, const core::robot::WaypointFollower& follower, std::size_t route_size);
  // A collision event for every contact the world began since the last call.
  void count_contacts(core::common::Time now, std::uint64_t contact_count, const core::common::Pose2D& pose);
  // The SLAM trajectory, the final mote map and the replay log among the record's files.
  void finish(const core::slam::RangeOnlySlam& slam);

 private:
  const scenario::Scenario& scenario_;
  output::RunRecord record_;
  core::io::Trajectory slam_path_;
  core::slam::ReplayLog replay_;
  std::uint64_t contacts_seen_ = 0;
  std::size_t next_index_ = 0;  // the route index of the next waypoint to be left behind
  std::size_t waypoints_reached_ = 0;
  std::size_t waypoints_skipped_ = 0;
};

}  // namespace smartobj::sim::cosim

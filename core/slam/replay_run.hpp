#pragma once
// Runs the SLAM facade over a replay log. Deterministic: the result is a pure function of
// (log, config, seed), so replaying an exported run with its seed and config reproduces its estimates.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/slam/range_only_slam.hpp"
#include "core/slam/replay_log.hpp"
#include "core/slam/replay_meta.hpp"

namespace smartobj::core::slam {

struct ReplayResult {
  std::vector<TruthPose> trajectory;   // the filter's pose after every odometry increment
  common::Pose2D final_pose;
  Eigen::Matrix3d final_pose_cov = Eigen::Matrix3d::Zero();
  std::vector<MoteEstimate> motes;     // by increasing id
};

// With the rssi sensor, range records are turned back into dBm with the config's path-loss model (the exact
// inverse of eq. (1)), so they flow through the same pipeline as RSSI rows; a range sensor reads them as the
// ranges they are, and refuses a log of rssi rows (ReplayLogError).
ReplayResult run_replay(const ReplayLog& log, const RangeOnlySlamConfig& config, std::uint64_t seed);

}  // namespace smartobj::core::slam

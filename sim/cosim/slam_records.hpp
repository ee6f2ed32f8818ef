#pragma once
// SLAM's records of a run: the mote table (motes.csv) and the replay log (replay.csv) with the meta keys
// that let `smartobj replay` rebuild exactly the filter configuration the run used.
#include <cstdint>
#include <string>
#include <vector>

#include "core/slam/range_only_slam.hpp"
#include "core/slam/replay_log.hpp"

namespace smartobj::sim::cosim {

// `id,initialized,init_time_s,x_m,y_m,cov_xx,cov_xy,cov_yy,observations,rejected`, one row per mote heard,
// numbers in their shortest exact form (so equal estimates give equal bytes).
std::string motes_csv(const std::vector<core::slam::MoteEstimate>& motes);

// Meta rows describing `config` and the seed of its random stream.
void add_slam_meta(core::slam::ReplayLog& log, const core::slam::RangeOnlySlamConfig& config, std::uint64_t seed);
// The configuration a log's meta rows describe (defaults for absent keys); the seed in `seed`.
// Throws core::slam::ReplayLogError naming the key on a malformed value.
core::slam::RangeOnlySlamConfig slam_config_from_meta(const core::slam::ReplayLog& log, std::uint64_t& seed);

}  // namespace smartobj::sim::cosim

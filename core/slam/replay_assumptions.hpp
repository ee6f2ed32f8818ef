#pragma once
// What a replay takes for granted where its log is silent, made explicit: the environment box inferred from
// the data (inferred_bounds.hpp) instead of a fixed default, the map frame's origin, and how many of the
// filter's settings the log gave. `smartobj replay` prints the summary before it runs, so a real data set's
// user sees what the filter was told and what it assumed.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/slam/environment_bounds.hpp"
#include "core/slam/range_only_slam.hpp"
#include "core/slam/replay_log.hpp"

namespace smartobj::core::slam {

enum class StartPoseSource { kLog, kFirstTruthPose, kOrigin };

struct ReplayAssumptions {
  bool bounds_inferred = false;        // the log has no bounds_m: config.bounds was inferred from its data
  bool bounds_unknown = false;         // ... and it had no data to infer them from: the default box stands
  StartPoseSource start = StartPoseSource::kLog;
  std::size_t settings_given = 0;      // filter settings (RangeOnlySlamConfig fields) the log's meta set
  std::size_t settings_total = 0;
};

// After apply_replay_meta: fills config.bounds from the data when the log gives none, and says what was assumed.
// Throws ReplayLogError when the inferred box is beyond kMaxBoundsCoordinateM (ranges of absurd length).
ReplayAssumptions complete_replay_config(const ReplayLog& log, RangeOnlySlamConfig& config);

// Lines for the user: the sensor model, the start pose, the settings; warnings (an inferred box) start "warning: ".
std::vector<std::string> describe_assumptions(const ReplayAssumptions& a, const RangeOnlySlamConfig& config);

}  // namespace smartobj::core::slam

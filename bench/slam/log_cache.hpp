#pragma once
// A directory of the benchmark's input data, one replay log per (source, sigma_dB, seed): a log found there is
// replayed instead of generated, a missing one is generated and saved. Why: the office_mission source's data
// depend on the filter (the mission's robot steers by its own map), so a new filter run on new missions changes
// the data and the method at once. Saved by one build and replayed by another, the same logs compare two filters
// on identical data (bench/slam/README.md, the same-data rows), and a cluster can generate once and replay many times.
//
// Files: <dir>/<source>_<sigma>db_seed<seed>.csv in core/slam/REPLAY_FORMAT.md, written whole under a temporary
// name and then renamed, so an interrupted run leaves no half log behind. With kRadioOnly, camera fixes and
// exclusions are dropped on reading too, so a log exported by `smartobj run` stays range-only here; kWhole keeps
// the log as the source made it (a benchmark that gives one filter everything a run exports).
#include <cstdint>
#include <string>

#include "bench/slam/slam_data_source.hpp"
#include "core/slam/replay_log.hpp"

namespace smartobj::bench::slam {

enum class LogContent { kRadioOnly, kWhole };

// Throws core::slam::ReplayLogError (naming the file) for a log that cannot be read or written.
core::slam::ReplayLog cached_or_generated(const SlamDataSource& source, std::uint64_t seed, double sigma_db,
                                          const std::string& dir, LogContent content = LogContent::kRadioOnly);

}  // namespace smartobj::bench::slam

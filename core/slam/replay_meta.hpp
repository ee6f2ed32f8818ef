#pragma once
// The filter's configuration in a replay log's meta rows (REPLAY_FORMAT.md): what `smartobj run` writes and
// `smartobj replay` reads, so a replay runs the filter exactly as the run did. The keys are
//  - every setting of RangeOnlySlamConfig's field list, by its scenario name below `slam:` (`sigma_db`,
//    `particle_filter.particles`, `reinitialisation.enabled`, ...);
//  - what the host derives from its world: `seed`, `bounds_m`, `start_pose`, `rssi_offset_dbm`, `walls`,
//    `calibration`;
//  - descriptive keys carried along for the reader (kDescriptiveMetaKeys).
// Any other key, or a key given twice, is an error naming its line (and the nearest known key): a misspelled
// setting must not run as if it said nothing. Version 1 logs, whose meta was free key/value, keep their other
// keys as notes.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/slam/range_only_slam.hpp"
#include "core/slam/replay_log.hpp"

namespace smartobj::core::slam {

inline constexpr std::array<const char*, 4> kDescriptiveMetaKeys{"source", "scenario", "description", "note"};

// Meta rows describing `config` completely (every listed setting, whatever its value) and the seed.
void write_slam_meta(ReplayLog& log, const RangeOnlySlamConfig& config, std::uint64_t seed);

// Applies every meta row of `log` to `config`; returns the `seed` row's value, if any. Without `start_pose`,
// the first true pose is the map frame's origin (a recorded dataset). Throws ReplayLogError
// "<source>:<line>: meta <key>: <what was expected>" on an unknown key or a malformed value.
std::optional<std::uint64_t> apply_replay_meta(const ReplayLog& log, RangeOnlySlamConfig& config);

// Every key apply_replay_meta knows, in a stable order (for messages and docs).
std::vector<std::string> known_meta_keys();

}  // namespace smartobj::core::slam

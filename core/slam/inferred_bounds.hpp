#pragma once
// The environment box of a log that gives none (no `bounds_m` meta row): the particle filter's prior must
// hold every mote, and a box too small keeps a mote out of the map for good (its particles are redrawn inside,
// its fixes outside are refused). Each mote lies within its true distance of the robot position where its
// strongest packet (or shortest range) was received; that distance is at most the measured one times the
// shadowing's 3-sigma factor exp(3 sigma ln10 / (10 n_p)); for a range sensor, the range with its 3-sigma
// noise and bias added and divided by its 3-sigma low scale. The box is the dead-reckoned path's, widened to
// hold that disc for every mote, plus a metre for the dead reckoning's drift.
#include <optional>

#include "core/slam/environment_bounds.hpp"
#include "core/slam/range_only_slam.hpp"
#include "core/slam/replay_log.hpp"

namespace smartobj::core::slam {

// nullopt when the log has no odometry and no packets (nothing to infer from).
std::optional<EnvironmentBounds> infer_bounds(const ReplayLog& log, const RangeOnlySlamConfig& config);

}  // namespace smartobj::core::slam

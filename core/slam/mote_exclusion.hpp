#pragma once
// Negative information about a mote: it is not within radius_m of (x, y). The mission learns it when the
// camera searched for the mote's object around its radio estimate, sweeping from at least two viewpoints
// (MissionConfig::not_seen_radius_m), and did not see it (RangeOnlySlam::exclude). The replay log records
// every exclusion offered, so replays stay exact.
#include <cstdint>

#include "core/common/time.hpp"

namespace smartobj::core::slam {

struct MoteExclusion {
  common::Time time;
  std::uint16_t mote_id = 0;
  double x_m = 0.0, y_m = 0.0;
  double radius_m = 0.0;
};

}  // namespace smartobj::core::slam

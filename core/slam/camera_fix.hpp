#pragma once
// A camera's fix of a mote's object, as SLAM consumes it (RangeOnlySlam::observe_fix): range and bearing
// from the robot centre at the fix's time (bearing positive to the left of the heading), with their standard
// deviations. The mission produces them when it has recognised the object and averaged still frames; the
// replay log records them so `smartobj replay` reproduces a mission's map exactly.
#include <cstdint>

#include "core/common/time.hpp"

namespace smartobj::core::slam {

struct CameraFix {
  common::Time time;
  std::uint16_t mote_id = 0;
  double range_m = 0.0;
  double bearing_rad = 0.0;
  double sigma_range_m = 0.1;
  double sigma_bearing_rad = 0.02;
};

}  // namespace smartobj::core::slam

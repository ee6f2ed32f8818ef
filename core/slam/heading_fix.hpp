#pragma once
// A measurement of the robot's heading alone, as SLAM consumes it (RangeOnlySlam::observe_heading): the
// floor compass (core/vision/floor_compass.hpp) reads it from the building's grid of floor lines. The
// heading is the robot's at the fix's time, in the map frame; the replay log records every fix offered.
#include "core/common/time.hpp"

namespace smartobj::core::slam {

struct HeadingFix {
  common::Time time;
  double heading_rad = 0.0;
  double sigma_rad = 0.02;
};

}  // namespace smartobj::core::slam

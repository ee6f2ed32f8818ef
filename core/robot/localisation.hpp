#pragma once
// Which pose the mission steers by and places its labels from.
#include "core/common/config_fields.hpp"

namespace smartobj::core::robot {

enum class Localisation {
  kDeadReckoning,  // odometry alone: smooth, but drifts without bound (1.1 m over an office mission)
  kSlam,           // the range-only SLAM pose: held by the mote map, jumps a little at each packet
};

inline const char* to_string(Localisation l) { return l == Localisation::kSlam ? "slam" : "dead_reckoning"; }

}  // namespace smartobj::core::robot

template <>
struct smartobj::core::config::EnumNames<smartobj::core::robot::Localisation> {
  static constexpr std::array values{std::pair{robot::Localisation::kDeadReckoning, "dead_reckoning"},
                                     std::pair{robot::Localisation::kSlam, "slam"}};
};

#pragma once
// Which pose the mission steers by and places its labels from.
namespace smartobj::core::robot {

enum class Localisation {
  kDeadReckoning,  // odometry alone: smooth, but drifts without bound (1.1 m over an office mission)
  kSlam,           // the range-only SLAM pose: held by the mote map, jumps a little at each packet
};

inline const char* to_string(Localisation l) { return l == Localisation::kSlam ? "slam" : "dead_reckoning"; }

}  // namespace smartobj::core::robot

#pragma once
// Go-to-goal controller for a differential-drive base: turn towards the next waypoint, then drive with
// a heading correction that slows down in turns. It sees only a pose estimate, never the truth.
#include <cstddef>
#include <vector>

#include "core/common/pose2d.hpp"

namespace smartobj::core::robot {

struct WheelSpeeds {
  double left_mps = 0.0;
  double right_mps = 0.0;
};

struct WaypointFollowerConfig {
  std::vector<common::Point2D> waypoints;
  bool loop = false;
  double cruise_speed_mps = 0.4;
  double goal_tolerance_m = 0.15;
  double wheel_base_m = 0.33;        // nominal, as the robot believes
  double max_wheel_speed_mps = 0.75;
  double heading_gain = 2.0;         // rad/s of turn rate per rad of heading error
  double turn_in_place_rad = 0.8;    // above this heading error, rotate without advancing
  double slow_down_radius_m = 0.5;   // approach speed ramps down inside this distance (last waypoint only)
};

class WaypointFollower {
 public:
  explicit WaypointFollower(WaypointFollowerConfig config);

  // Wheel set points for the current pose estimate; advances to the next waypoint when close enough.
  WheelSpeeds update(const common::Pose2D& pose);
  bool finished() const { return finished_; }
  std::size_t target_index() const { return index_; }
  std::size_t laps() const { return laps_; }

 private:
  WheelSpeeds command(double v, double omega) const;

  WaypointFollowerConfig config_;
  std::size_t index_ = 0;
  std::size_t laps_ = 0;
  bool finished_ = false;
};

}  // namespace smartobj::core::robot

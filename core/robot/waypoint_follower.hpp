#pragma once
// Go-to-goal controller for a differential-drive base: turn towards the next waypoint, then drive with
// a heading correction that slows down in turns. It sees only a pose estimate, never the truth.
#include <cstddef>
#include <vector>

#include "core/common/config_fields.hpp"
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
  // Approach speed ramps down inside this distance of the last waypoint and of one the robot turns at on the spot.
  double slow_down_radius_m = 0.5;   // 0: none
  int max_stalls_per_waypoint = 3;   // a waypoint stalled on this often is given up (RouteDriver)

  static constexpr const char* kDefinedIn = "core/robot/waypoint_follower.hpp";
  // waypoints are the route itself; wheel_base_m and max_wheel_speed_mps are the robot's (robot.*).
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using config::Range;
    v.field(c.loop, {"loop", "", {}, "drive the route again from its first waypoint when it ends"});
    v.field(c.cruise_speed_mps, {"cruise_speed_mps", "m/s", Range::between(0.01, 5), "forward speed between waypoints (at most robot.max_wheel_speed_mps)"});
    v.field(c.goal_tolerance_m, {"goal_tolerance_m", "m", Range::between(0.01, 5), "a waypoint counts as reached within this"});
    v.field(c.heading_gain, {"heading_gain", "1/s", Range::between(0.01, 100), "turn rate per radian of heading error"});
    v.field(c.turn_in_place_rad, {"turn_in_place", "rad", Range::between(0.01, 3.1416), "above this heading error the robot turns without advancing"});
    v.field(c.slow_down_radius_m, {"slow_down_radius_m", "m", Range::between(0, 10), "the approach to the last waypoint, and to one the route turns at on the spot, slows down inside this; 0: none"});
    v.field(c.max_stalls_per_waypoint, {"max_stalls_per_waypoint", "", Range::between(1, 1000), "stalls on the way to one waypoint before it is skipped (clutter the route was not drawn around)"});
  }
};

class WaypointFollower {
 public:
  explicit WaypointFollower(WaypointFollowerConfig config);

  // Wheel set points for the current pose estimate; advances to the next waypoint when close enough.
  WheelSpeeds update(const common::Pose2D& pose);
  // Gives the current waypoint up (it cannot be reached) and heads for the next.
  void skip();
  bool finished() const { return finished_; }
  std::size_t target_index() const { return index_; }
  std::size_t laps() const { return laps_; }
  // Waypoints reached, and given up (skip).
  std::size_t reached() const { return reached_; }
  std::size_t skipped() const { return skipped_; }
  const WaypointFollowerConfig& config() const { return config_; }

 private:
  // Whether the route turns at the current waypoint by more than turn_in_place_rad (so the robot stops to turn).
  bool sharp_turn_at_goal(const common::Pose2D& pose) const;
  WheelSpeeds command(double v, double omega) const;
  // Slowest approach to such a turn, as a fraction of cruise speed (so the waypoint is still reached).
  static constexpr double kMinTurnApproach = 0.25;
  // On to the next waypoint; false when the route has ended.
  bool advance();

  WaypointFollowerConfig config_;
  std::size_t index_ = 0;
  std::size_t laps_ = 0;
  std::size_t reached_ = 0;
  std::size_t skipped_ = 0;
  bool finished_ = false;
};

}  // namespace smartobj::core::robot

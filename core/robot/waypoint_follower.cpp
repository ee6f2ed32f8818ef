#include "core/robot/waypoint_follower.hpp"

#include <algorithm>
#include <cmath>

namespace smartobj::core::robot {

WaypointFollower::WaypointFollower(WaypointFollowerConfig config) : config_(std::move(config)) {
  finished_ = config_.waypoints.empty();
}

WheelSpeeds WaypointFollower::command(double v, double omega) const {
  double left = v - omega * config_.wheel_base_m / 2;
  double right = v + omega * config_.wheel_base_m / 2;
  // Scale both wheels together so a saturated turn keeps its curvature.
  const double peak = std::max(std::abs(left), std::abs(right));
  if (peak > config_.max_wheel_speed_mps) {
    left *= config_.max_wheel_speed_mps / peak;
    right *= config_.max_wheel_speed_mps / peak;
  }
  return {left, right};
}

bool WaypointFollower::advance() {
  if (++index_ < config_.waypoints.size()) return true;
  index_ = 0;
  ++laps_;
  finished_ = !config_.loop;
  return !finished_;
}

void WaypointFollower::skip() {
  if (finished_) return;
  ++skipped_;
  advance();
}

bool WaypointFollower::sharp_turn_at_goal(const common::Pose2D& pose) const {
  const auto& wps = config_.waypoints;
  const std::size_t next = index_ + 1 < wps.size() ? index_ + 1 : (config_.loop ? 0 : index_);
  if (next == index_) return false;
  const common::Point2D goal = wps[index_], after = wps[next];
  const double in = std::atan2(goal.y - pose.y, goal.x - pose.x);
  const double out = std::atan2(after.y - goal.y, after.x - goal.x);
  return std::abs(common::wrap_angle(out - in)) > config_.turn_in_place_rad;
}

WheelSpeeds WaypointFollower::update(const common::Pose2D& pose) {
  if (finished_) return {};
  const auto& wps = config_.waypoints;
  // Skip every waypoint already reached (a fast robot may reach two in one tick).
  for (;;) {
    const common::Point2D goal = wps[index_];
    if (std::hypot(goal.x - pose.x, goal.y - pose.y) > config_.goal_tolerance_m) break;
    ++reached_;
    if (!advance()) return {};
  }
  const common::Point2D goal = wps[index_];
  const double dx = goal.x - pose.x, dy = goal.y - pose.y;
  const double distance = std::hypot(dx, dy);
  const double error = common::wrap_angle(std::atan2(dy, dx) - pose.theta);
  const double omega = config_.heading_gain * error;
  if (std::abs(error) > config_.turn_in_place_rad) return command(0.0, omega);
  double v = config_.cruise_speed_mps * std::cos(error);
  const bool last = !config_.loop && index_ + 1 == wps.size();
  if (config_.slow_down_radius_m > 0) {
    if (last) {
      v *= std::min(1.0, distance / config_.slow_down_radius_m + 0.2);
    } else if (sharp_turn_at_goal(pose)) {
      // A turn the robot makes on the spot: arriving at cruise speed, the wheels' acceleration limit swings the
      // body on through the turn, towards the corner the path turns round (a door frame, a desk's end).
      const double beyond = std::max(0.0, distance - config_.goal_tolerance_m);
      v *= std::clamp(beyond / config_.slow_down_radius_m, kMinTurnApproach, 1.0);
    }
  }
  return command(v, omega);
}

}  // namespace smartobj::core::robot

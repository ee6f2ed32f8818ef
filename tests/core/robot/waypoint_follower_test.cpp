#include "core/robot/waypoint_follower.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/robot/dead_reckoning.hpp"

namespace smartobj::core::robot {
namespace {

// Ideal differential-drive kinematics: enough to check the controller's geometry.
common::Pose2D integrate(common::Pose2D p, WheelSpeeds w, double base, double dt) {
  const double v = (w.left_mps + w.right_mps) / 2, omega = (w.right_mps - w.left_mps) / base;
  p.x += v * dt * std::cos(p.theta + omega * dt / 2);
  p.y += v * dt * std::sin(p.theta + omega * dt / 2);
  p.theta = common::wrap_angle(p.theta + omega * dt);
  return p;
}

TEST(WaypointFollower, VisitsEveryWaypointInOrderAndStops) {
  WaypointFollowerConfig config;
  config.waypoints = {{2, 0}, {2, 2}, {0, 2}};
  WaypointFollower follower(config);
  common::Pose2D pose{0, 0, 0};
  std::size_t last_index = 0;
  double min_distance_to_second = 1e9;
  for (int i = 0; i < 20 * 60 && !follower.finished(); ++i) {
    pose = integrate(pose, follower.update(pose), config.wheel_base_m, 0.05);
    ASSERT_GE(follower.target_index() + (follower.finished() ? 3 : 0), last_index);
    last_index = follower.target_index();
    min_distance_to_second = std::min(min_distance_to_second, std::hypot(pose.x - 2, pose.y - 2));
  }
  EXPECT_TRUE(follower.finished());
  EXPECT_LT(std::hypot(pose.x - 0, pose.y - 2), config.goal_tolerance_m + 1e-9);
  EXPECT_LT(min_distance_to_second, config.goal_tolerance_m + 1e-9);
}

TEST(WaypointFollower, SlowsDownBeforeATurnItMakesOnTheSpot) {
  WaypointFollowerConfig turn;
  turn.waypoints = {{2, 0}, {2, 2}, {4, 2}};
  WaypointFollowerConfig straight = turn;
  straight.waypoints = {{2, 0}, {4, 0}, {4, 2}};
  const common::Pose2D near{1.6, 0, 0};  // 0.4 m before the first waypoint, heading at it
  const auto speed = [](WheelSpeeds w) { return (w.left_mps + w.right_mps) / 2; };
  const double turning = speed(WaypointFollower(turn).update(near));
  EXPECT_NEAR(speed(WaypointFollower(straight).update(near)), straight.cruise_speed_mps, 1e-9);
  EXPECT_LT(turning, 0.6 * turn.cruise_speed_mps);
  EXPECT_GE(turning, 0.25 * turn.cruise_speed_mps - 1e-9);  // WaypointFollower::kMinTurnApproach
  // Far from the turn it cruises.
  EXPECT_NEAR(speed(WaypointFollower(turn).update({0, 0, 0})), turn.cruise_speed_mps, 1e-9);
}

TEST(WaypointFollower, WheelSpeedsNeverExceedTheLimit) {
  WaypointFollowerConfig config;
  config.waypoints = {{-3, 0.1}};
  config.cruise_speed_mps = 2.0;
  config.max_wheel_speed_mps = 0.5;
  WaypointFollower follower(config);
  common::Pose2D pose{0, 0, 0};
  for (int i = 0; i < 400 && !follower.finished(); ++i) {
    const WheelSpeeds w = follower.update(pose);
    EXPECT_LE(std::abs(w.left_mps), 0.5 + 1e-12);
    EXPECT_LE(std::abs(w.right_mps), 0.5 + 1e-12);
    pose = integrate(pose, w, config.wheel_base_m, 0.05);
  }
  EXPECT_TRUE(follower.finished());
}

TEST(WaypointFollower, LoopingRouteCountsLaps) {
  WaypointFollowerConfig config;
  config.waypoints = {{1, 0}, {1, 1}, {0, 1}, {0, 0}};
  config.loop = true;
  WaypointFollower follower(config);
  common::Pose2D pose{0, 0, 0};
  for (int i = 0; i < 20 * 120; ++i) pose = integrate(pose, follower.update(pose), config.wheel_base_m, 0.05);
  EXPECT_FALSE(follower.finished());
  EXPECT_GE(follower.laps(), 3u);
}

TEST(DeadReckoning, IntegratesAnArcExactly) {
  // A quarter circle of radius 1 in 100 increments ends at (1, 1) facing +y.
  DeadReckoning dr({0, 0, 0});
  const double quarter = std::acos(-1.0) / 2;
  for (int i = 0; i < 100; ++i) dr.apply({common::Time::ms(i), quarter / 100, quarter / 100});
  EXPECT_NEAR(dr.pose().x, 1.0, 1e-4);
  EXPECT_NEAR(dr.pose().y, 1.0, 1e-4);
  EXPECT_NEAR(dr.pose().theta, quarter, 1e-12);
  EXPECT_NEAR(dr.distance_m(), quarter, 1e-12);
}

}  // namespace
}  // namespace smartobj::core::robot

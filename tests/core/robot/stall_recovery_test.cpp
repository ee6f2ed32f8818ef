// StallRecovery's escape retraces the path the robot came by; RouteDriver skips a waypoint it keeps
// stalling on. The escape tests run on the kinematic FakeBase with a rectangular body, in a pocket like the
// one of generated building 16: a desk below, a wall to the right, a box on the floor in front, too tight to
// turn in; the trail tests feed poses.
#include "core/robot/stall_recovery.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/robot/route_driver.hpp"
#include "tests/core/robot/fake_robot_ports.hpp"

namespace smartobj::core::robot {
namespace {

using common::Point2D;
using common::Pose2D;
using common::Time;
using testing::FakeBase;
using testing::FakeTimer;

struct Box {
  double x0, y0, x1, y1;
};

// The robot's body (0.44 x 0.38 m, centred on the pose) against an axis-aligned box: separating axes.
bool body_overlaps(const Pose2D& p, const Box& b) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  std::array<Point2D, 4> body;
  int k = 0;
  for (double u : {-0.22, 0.22})
    for (double v : {-0.19, 0.19}) body[k++] = {p.x + u * c - v * s, p.y + u * s + v * c};
  const std::array<Point2D, 4> box{{{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}}};
  for (const Point2D axis : {Point2D{1, 0}, Point2D{0, 1}, Point2D{c, s}, Point2D{-s, c}}) {
    auto span = [&](const std::array<Point2D, 4>& pts) {
      double lo = 1e9, hi = -1e9;
      for (const auto& q : pts) {
        const double d = q.x * axis.x + q.y * axis.y;
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
      return std::pair{lo, hi};
    };
    const auto [a0, a1] = span(body);
    const auto [b0, b1] = span(box);
    if (a1 < b0 || b1 < a0) return false;
  }
  return true;
}

// A corridor 0.75 m wide between a desk (below) and a wall (above) that ends at a wall on the right, with a
// box on the floor at its end: the gap between desk and box (0.55 m) is narrower than the body's turning
// circle (0.58 m).
const std::vector<Box> kPocket{{9.18, 0.3, 9.88, 1.7},    // desk
                               {9.925, 0, 10.1, 4},       // wall, right
                               {6.0, 2.45, 10.1, 2.55},   // wall, above
                               {9.57, 2.25, 9.87, 2.35}}; // box on the floor

bool in_pocket_obstacle(const Pose2D& p) {
  for (const auto& b : kPocket)
    if (body_overlaps(p, b)) return true;
  return false;
}

FakeBase::Config pocket_base(Pose2D start) {
  FakeBase::Config c;
  c.start = start;
  c.blocked = in_pocket_obstacle;
  return c;
}

WaypointFollowerConfig route(std::vector<Point2D> waypoints) {
  WaypointFollowerConfig c;
  c.waypoints = std::move(waypoints);
  c.cruise_speed_mps = 0.3;
  return c;
}

TEST(StallRecovery, KeepsThePathItDrivesBackOver) {
  StallRecovery r;
  // East 1 m, then back west over the same line: the way back is the way just driven, not a loop.
  for (int i = 0; i <= 100; ++i) r.observe({0.01 * i, 0, 0});
  for (int i = 0; i <= 50; ++i) r.observe({1.0 - 0.01 * i, 0, std::numbers::pi});
  ASSERT_FALSE(r.trail().empty());
  EXPECT_NEAR(r.trail().back().x, 0.5, 0.05);
  EXPECT_NEAR(r.trail().back().theta, std::numbers::pi, 1e-9);
  EXPECT_GT(r.trail().size(), 25u);
}

TEST(StallRecovery, ForgetsTheLoopsOfItsPath) {
  StallRecovery r;
  // East 1 m, a loop back to 0.5 m (north, west, then south, turning east as it meets the line: within 90
  // degrees of the path's heading there, so a loop), then on east: the remembered path is the straight one.
  const double pi = std::numbers::pi;
  for (int i = 0; i <= 100; ++i) r.observe({0.01 * i, 0, 0});
  for (int i = 0; i <= 50; ++i) r.observe({1.0, 0.01 * i, pi / 2});
  for (int i = 0; i <= 50; ++i) r.observe({1.0 - 0.01 * i, 0.5, pi});
  for (int i = 0; i <= 50; ++i) r.observe({0.5, 0.5 - 0.01 * i, i < 40 ? -pi / 2 : -pi / 4});
  for (int i = 0; i <= 100; ++i) r.observe({0.5 + 0.01 * i, 0, 0});
  ASSERT_FALSE(r.trail().empty());
  for (const auto& q : r.trail()) EXPECT_NEAR(q.y, 0.0, 1e-9) << "at x " << q.x;
  EXPECT_NEAR(r.trail().back().x, 1.5, 0.05);
}

TEST(StallRecovery, RetracesThePathItCameByWhenItStalls) {
  FakeTimer timer;
  FakeBase base(timer, pocket_base({8.2, 2.0, 0}));
  RouteDriver driver(base, timer, route({{9.43, 2.0}, {9.6, 3.2}}), base.pose(), Time::ms(50));
  base.set_handler([&](const ports::OdometryIncrement& inc) { driver.on_odometry(inc); });
  driver.start();
  // It reaches the first waypoint, then stalls turning towards the second (beyond the box and the wall).
  while (driver.stall_recovery().recoveries() == 0 && timer.now() < Time::s(30)) timer.advance(Time::ms(50));
  ASSERT_EQ(driver.stall_recovery().recoveries(), 1) << "never stalled in the pocket";
  EXPECT_EQ(driver.stall_recovery().retraces(), 1);
  const Pose2D stalled = base.pose();
  // The escape reverses along the way in: it stays on the corridor's centre line (y = 2), with no turn on
  // the spot that would shift it into the corner.
  double farthest_back = 0;
  while (driver.stall_recovery().recovering()) {
    timer.advance(Time::ms(50));
    farthest_back = std::max(farthest_back, std::hypot(base.pose().x - stalled.x, base.pose().y - stalled.y));
    EXPECT_LT(base.pose().x, stalled.x + 0.02) << "pushed further in at t " << timer.now().seconds();
    if (base.pose().x < stalled.x - 0.1) {
      EXPECT_NEAR(base.pose().y, 2.0, 0.05) << "off the way in";
    }
  }
  EXPECT_GT(farthest_back, 0.3);
  EXPECT_EQ(driver.stall_recovery().fallbacks(), 0);
}

TEST(RouteDriver, SkipsAWaypointItKeepsStallingOnAndDrivesOn) {
  FakeTimer timer;
  FakeBase base(timer, pocket_base({8.2, 2.0, 0}));
  // The second waypoint is beyond the box (unreachable); the third is back out of the pocket.
  RouteDriver driver(base, timer, route({{9.43, 2.0}, {9.6, 3.2}, {7.5, 2.0}}), base.pose(), Time::ms(50));
  base.set_handler([&](const ports::OdometryIncrement& inc) { driver.on_odometry(inc); });
  driver.start();
  while (!driver.follower().finished() && timer.now() < Time::s(120)) timer.advance(Time::ms(50));
  ASSERT_TRUE(driver.follower().finished()) << "still in the pocket at " << base.pose().x << ", " << base.pose().y;
  EXPECT_EQ(driver.follower().skipped(), 1u);
  EXPECT_EQ(driver.stall_recovery().recoveries(), driver.follower().config().max_stalls_per_waypoint);
  EXPECT_NEAR(base.pose().x, 7.5, 0.2);
}

// A box on the floor (not in the floor plan) across the straight way between two waypoints, in an open room.
bool on_floor_box(const Pose2D& p) { return body_overlaps(p, {2.8, 1.7, 3.2, 2.3}); }

TEST(RouteDriver, GoesRoundClutterItStalledOnWithAFloorPlan) {
  FloorPlan room;
  room.min = {0, 0};
  room.max = {6, 4};
  for (const bool with_plan : {false, true}) {
    FakeTimer timer;
    FakeBase::Config c;
    c.start = {1.0, 2.0, 0};
    c.blocked = on_floor_box;
    FakeBase base(timer, c);
    RouteDriver driver(base, timer, route({{2.0, 2.0}, {5.0, 2.0}}), base.pose(), Time::ms(50));
    if (with_plan) driver.plan_round_clutter(room, {.clearance_m = 0.32});
    base.set_handler([&](const ports::OdometryIncrement& inc) { driver.on_odometry(inc); });
    driver.start();
    while (!driver.follower().finished() && timer.now() < Time::s(120)) timer.advance(Time::ms(50));
    ASSERT_TRUE(driver.follower().finished()) << (with_plan ? "with" : "without") << " the plan";
    if (with_plan) {
      // One stall, then round the box to the waypoint beyond it.
      EXPECT_EQ(driver.stall_recovery().recoveries(), 1);
      EXPECT_EQ(driver.follower().skipped(), 0u);
      EXPECT_GE(driver.detours(), 1);
      EXPECT_NEAR(base.pose().x, 5.0, 0.2);
    } else {
      // Straight at it until the waypoint is given up.
      EXPECT_EQ(driver.stall_recovery().recoveries(), driver.follower().config().max_stalls_per_waypoint);
      EXPECT_EQ(driver.follower().skipped(), 1u);
    }
  }
}

}  // namespace
}  // namespace smartobj::core::robot

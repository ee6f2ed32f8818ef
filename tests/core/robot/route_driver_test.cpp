// RouteDriver steers by its dead reckoning unless it is given another pose to steer by (the SLAM pose,
// route.localisation: slam); dead reckoning goes on either way. A waypoint it keeps stalling on is skipped,
// and so are those after it that a wall cuts off from where it stands.
#include "core/robot/route_driver.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/mote/fake_ports.hpp"

namespace smartobj::core::robot {
namespace {

using common::Time;

struct RecordingDrive final : ports::Drive {
  void set_wheel_speeds(double l, double r) override {
    left = l;
    right = r;
  }
  double left = 0.0, right = 0.0;
};

WaypointFollowerConfig due_east() {
  WaypointFollowerConfig c;
  c.waypoints = {{5.0, 0.0}};
  return c;
}

TEST(RouteDriver, SteersByDeadReckoningByDefault) {
  RecordingDrive drive;
  testing::FakeTimer timer;
  RouteDriver driver(drive, timer, due_east(), {0, 0, 0}, Time::ms(50));
  driver.start();
  EXPECT_GT(drive.left, 0.0);
  EXPECT_DOUBLE_EQ(drive.left, drive.right);  // the waypoint is dead ahead
}

TEST(RouteDriver, SteersByTheGivenPoseAndStillDeadReckons) {
  RecordingDrive drive;
  testing::FakeTimer timer;
  RouteDriver driver(drive, timer, due_east(), {0, 0, 0}, Time::ms(50));
  // The other estimate puts the robot 1 m north of its dead reckoning: the waypoint is to its right.
  driver.steer_by([] { return common::Pose2D{0.0, 1.0, 0.0}; });
  driver.start();
  EXPECT_GT(drive.left, drive.right);
  driver.on_odometry({Time::ms(20), 0.1, 0.0});
  EXPECT_DOUBLE_EQ(driver.odometry_estimate().pose().x, 0.1);
}

TEST(RouteDriver, DetectsAStallFromTheOdometryWhileTheSteeringPoseJitters) {
  RecordingDrive drive;
  testing::FakeTimer timer;
  RouteDriver driver(drive, timer, due_east(), {0, 0, 0}, Time::ms(50));
  // A SLAM pose that jumps 5 cm at every control tick, as packet updates can; the wheels report no motion.
  driver.steer_by([&timer] {
    const int tick = static_cast<int>(std::lround(timer.now().seconds() / 0.05));
    return common::Pose2D{0.05 * (tick % 2), 0.0, 0.0};
  });
  driver.start();
  timer.advance(Time::ms(1500));
  EXPECT_EQ(driver.stall_recovery().recoveries(), 1);
  EXPECT_LT(drive.left, 0.0);  // backing off
  EXPECT_LT(drive.right, 0.0);
}

// A base that never moves: every waypoint stalls, and the robot stays at the start. The first skip, of
// (5, 0), lands on (5, 5), which a wall cuts off when `cut_off` says so.
struct FirstSkip {
  std::size_t target = 0, skipped = 0, laps = 0;
  bool finished = false;
};
FirstSkip first_skip(bool with_straight_check, bool loop, bool (*cut_off)(common::Point2D)) {
  RecordingDrive drive;
  testing::FakeTimer timer;
  WaypointFollowerConfig c;
  c.waypoints = {{5.0, 0.0}, {5.0, 5.0}, {0.0, 2.0}};
  c.loop = loop;
  RouteDriver driver(drive, timer, c, {0, 0, 0}, Time::ms(50));
  if (with_straight_check)
    driver.set_straight_check([cut_off](common::Point2D from, common::Point2D to) {
      EXPECT_LT(std::hypot(from.x, from.y), 0.05);  // judged from where the robot is
      return !cut_off(to);
    });
  driver.start();
  for (int i = 0; i < 4000 && driver.follower().skipped() == 0; ++i) timer.advance(Time::ms(50));
  return {driver.follower().target_index(), driver.follower().skipped(), driver.follower().laps(),
          driver.follower().finished()};
}

bool behind_the_wall(common::Point2D p) { return p.x == 5.0 && p.y == 5.0; }
bool everything(common::Point2D) { return true; }

TEST(RouteDriver, AfterASkipGoesOnToTheFirstWaypointNoWallCutsOff) {
  EXPECT_EQ(first_skip(false, false, behind_the_wall).target, 1U);
  const FirstSkip s = first_skip(true, false, behind_the_wall);
  EXPECT_EQ(s.target, 2U);
  EXPECT_EQ(s.skipped, 2U);
  EXPECT_FALSE(s.finished);
}

TEST(RouteDriver, WithEveryWaypointCutOffARouteEndsAndALoopKeepsItsNext) {
  EXPECT_TRUE(first_skip(true, false, everything).finished);
  const FirstSkip loop = first_skip(true, true, everything);
  EXPECT_FALSE(loop.finished);
  EXPECT_EQ(loop.target, 1U);
  EXPECT_EQ(loop.skipped, 1U);
  EXPECT_EQ(loop.laps, 0U);
}

}  // namespace
}  // namespace smartobj::core::robot

// RouteDriver steers by its dead reckoning unless it is given another pose to steer by (the SLAM pose,
// route.localisation: slam); dead reckoning goes on either way.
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

}  // namespace
}  // namespace smartobj::core::robot

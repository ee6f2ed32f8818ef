#include "core/robot/passage_probe.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/robot/floor_plans.hpp"

namespace smartobj::core::robot {
namespace {

using common::Point2D;
using common::Pose2D;

// The shared test room: a door between y = 1.5 and 2.5 in the wall at x = 3.
GridPlanner room_with_door() { return GridPlanner(test::room_with_door()); }

TEST(PassageProbe, NoStallNoShift) {
  const PassageProbe probe;
  const Pose2D p{1.0, 2.0, 0.3};
  const Pose2D s = probe.steering(p);
  EXPECT_EQ(s.x, p.x);
  EXPECT_EQ(s.y, p.y);
  EXPECT_EQ(s.theta, p.theta);
  EXPECT_EQ(probe.stalls(), 0);
}

TEST(PassageProbe, FirstMovesTheTruePathAwayFromTheNearerJambThenSweepsBothSidesFarther) {
  const GridPlanner plan = room_with_door();
  PassageProbe probe;
  // Heading east into the door, by its pose 0.25 m above the lower jamb (y = 1.5) and 0.75 m below the upper.
  const Pose2D at{2.7, 1.75, 0.0};
  const double expected_y[] = {-0.25, 0.25, -0.45, 0.45, -0.25};
  for (int k = 0; k < 5; ++k) {
    // Later stalls happen elsewhere and facing elsewhere: the sweep's direction stays the first one.
    probe.on_stall(k == 0 ? at : Pose2D{2.8, 2.3, 0.4}, plan);
    EXPECT_NEAR(probe.offset().x, 0.0, 1e-12) << k;
    EXPECT_NEAR(probe.offset().y, expected_y[k], 1e-12) << k;
  }
  EXPECT_EQ(probe.stalls(), 5);
  // Steering by pose + offset: with the first shift the robot steers as if it were 0.25 m lower, so it
  // drives 0.25 m higher, away from the lower jamb it touched.
  PassageProbe first;
  first.on_stall(at, plan);
  const Pose2D s = first.steering(at);
  EXPECT_NEAR(s.x, 2.7, 1e-12);
  EXPECT_NEAR(s.y, 1.5, 1e-12);
  EXPECT_EQ(s.theta, 0.0);
}

TEST(PassageProbe, TheNearerSideIsJudgedInTheRobotsFrame) {
  const GridPlanner plan = room_with_door();
  PassageProbe probe;
  // Heading west out of the door, by its pose near the upper jamb: the upper jamb is on its right now.
  probe.on_stall({3.3, 2.3, 3.141592653589793}, plan);
  EXPECT_NEAR(probe.offset().y, 0.25, 1e-9);  // steer as if higher: the true path moves down, off the jamb
  EXPECT_NEAR(probe.offset().x, 0.0, 1e-9);
}

TEST(PassageProbe, ShiftsAcrossTheHeadingNotAlongAWorldAxis) {
  const GridPlanner plan = room_with_door();
  PassageProbe probe;
  // Into the door at 0.5 rad, 0.11 m from the lower jamb's end on its right: the shift is along the robot's
  // right, (sin 0.5, -cos 0.5), not straight down.
  probe.on_stall({2.75, 1.8, 0.5}, plan);
  EXPECT_NEAR(probe.offset().x, 0.25 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(probe.offset().y, -0.25 * std::cos(0.5), 1e-12);
}

TEST(PassageProbe, ACentredStallInASymmetricDoorShiftsLeft) {
  const GridPlanner plan = room_with_door();
  PassageProbe probe;
  probe.on_stall({2.7, 2.0, 0.0}, plan);  // both jambs 0.5 m off: a tie, which goes to the robot's left
  EXPECT_NEAR(probe.offset().x, 0.0, 1e-12);
  EXPECT_NEAR(probe.offset().y, 0.25, 1e-12);
}

}  // namespace
}  // namespace smartobj::core::robot

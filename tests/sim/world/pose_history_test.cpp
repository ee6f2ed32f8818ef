#include "sim/world/pose_history.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "sim/world/world.hpp"
#include "tests/sim/world/test_scenarios.hpp"

namespace smartobj::sim::world {
namespace {
using namespace core::common::time_literals;

TEST(PoseHistory, InterpolatesLinearly) {
  PoseHistory h(8);
  h.push(0_ms, {0.0, 0.0, 0.0});
  h.push(10_ms, {1.0, 2.0, 0.4});
  const Pose2D p = h.pose_at(2500_us);
  EXPECT_DOUBLE_EQ(p.x, 0.25);
  EXPECT_DOUBLE_EQ(p.y, 0.5);
  EXPECT_DOUBLE_EQ(p.theta, 0.1);
  EXPECT_DOUBLE_EQ(h.pose_at(10_ms).x, 1.0);
}

TEST(PoseHistory, HeadingTakesTheShortArcAcrossPi) {
  PoseHistory h(4);
  h.push(0_ms, {0.0, 0.0, 3.0});
  h.push(10_ms, {0.0, 0.0, -3.0});  // 0.283 rad away through pi, not 6 rad through 0
  const double mid = h.pose_at(5_ms).theta;
  EXPECT_NEAR(std::abs(mid), std::numbers::pi, 1e-12);
}

TEST(PoseHistory, ClampsOutsideTheBuffer) {
  PoseHistory h(4);
  h.push(10_ms, {1.0, 0.0, 0.0});
  h.push(20_ms, {2.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(h.pose_at(0_ms).x, 1.0);
  EXPECT_DOUBLE_EQ(h.pose_at(1_s).x, 2.0);
  EXPECT_FALSE(h.covers(0_ms));
  EXPECT_TRUE(h.covers(15_ms));
}

TEST(PoseHistory, RingKeepsTheNewestSamples) {
  PoseHistory h(3);
  for (int i = 0; i < 10; ++i) h.push(core::common::Time::ms(10 * i), {static_cast<double>(i), 0.0, 0.0});
  EXPECT_EQ(h.size(), 3u);
  EXPECT_EQ(h.oldest().time, 70_ms);
  EXPECT_EQ(h.newest().time, 90_ms);
  EXPECT_DOUBLE_EQ(h.pose_at(75_ms).x, 7.5);
  EXPECT_DOUBLE_EQ(h.pose_at(85_ms).x, 8.5);
}

TEST(PoseHistory, UnevenSpacingAndErrors) {
  PoseHistory h(8);
  EXPECT_THROW(h.pose_at(0_ms), std::logic_error);
  h.push(0_ms, {0.0, 0.0, 0.0});
  h.push(1_ms, {1.0, 0.0, 0.0});
  h.push(11_ms, {2.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(h.pose_at(6_ms).x, 1.5);
  EXPECT_THROW(h.push(5_ms, {}), std::invalid_argument);
}

TEST(PoseHistory, WorldRecordsEveryStepOverTheConfiguredSpan) {
  scenario::Scenario s = testing::open_floor();
  WorldConfig opt;
  opt.history_s = 2.0;
  World w(s, core::common::Rng(1), opt);
  testing::drive(w, 0.5, 0.5, 5.0);
  const PoseHistory& h = w.history();
  EXPECT_EQ(h.newest().time, 5_s);
  EXPECT_LE(h.oldest().time, 3_s);
  EXPECT_DOUBLE_EQ(w.pose_at(5_s).x, w.pose().x);
  // Cruising at 0.5 m/s: 5 ms before the end is 2.5 mm behind.
  EXPECT_NEAR(w.pose().x - w.pose_at(4995_ms).x, 0.0025, 1e-5);
}

}  // namespace
}  // namespace smartobj::sim::world

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/common/pose2d.hpp"
#include "core/common/time.hpp"

namespace smartobj::core::common {
namespace {
using namespace time_literals;

TEST(Time, HelpersAreExactIntegerNanoseconds) {
  EXPECT_EQ((1_s).count_ns(), 1'000'000'000);
  EXPECT_EQ((10_ms + 5_us + 3_ns).count_ns(), 10'005'003);
  EXPECT_EQ(Time::from_seconds(0.1).count_ns(), 100'000'000);
  EXPECT_EQ(Time::from_seconds(1e-9 * 2.6).count_ns(), 3);
  EXPECT_DOUBLE_EQ((1500_ms).seconds(), 1.5);
  EXPECT_LT(1_ms, 1001_us);
  EXPECT_EQ((1_s) / (10_ms), 100);
}

TEST(Pose2D, ComposeThenInverseIsIdentity) {
  const Pose2D a{1.0, 2.0, 0.7};
  const Pose2D b{-0.5, 0.25, -2.0};
  const Pose2D c = a.compose(b);
  const Pose2D back = a.inverse().compose(c);
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(back.theta, b.theta, 1e-12);
}

TEST(Pose2D, WrapAngleStaysInHalfOpenInterval) {
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(2 * std::numbers::pi + 0.1), 0.1, 1e-12);
}

}  // namespace
}  // namespace smartobj::core::common

namespace smartobj::core::common {
namespace {

TEST(TimeFromSeconds, NanAndTimesBeyondTheNanosecondCountThrowInsteadOfWrapping) {
  EXPECT_EQ(Time::from_seconds(9.0e9).count_ns(), 9'000'000'000'000'000'000);
  EXPECT_THROW(Time::from_seconds(1e10), std::out_of_range);
  EXPECT_THROW(Time::from_seconds(-1e300), std::out_of_range);
  EXPECT_THROW(Time::from_seconds(std::nan("")), std::out_of_range);
  EXPECT_THROW(Time::from_seconds(std::numeric_limits<double>::infinity()), std::out_of_range);
}

}  // namespace
}  // namespace smartobj::core::common

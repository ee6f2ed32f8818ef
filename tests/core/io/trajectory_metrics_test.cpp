#include "core/io/trajectory_metrics.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace smartobj::core::io {
namespace {

using common::Pose2D;
using common::Time;

// A straight drive along x, 0.25 m every 100 ms (exact in binary, so 1 m pairs fall on samples).
Trajectory straight(std::size_t samples) {
  Trajectory t;
  for (std::size_t i = 0; i < samples; ++i) t.push_back({Time::ms(100 * static_cast<std::int64_t>(i)), {0.25 * static_cast<double>(i), 0.0, 0.0}});
  return t;
}

TEST(TrajectoryErrors, AnExactEstimateHasNoError) {
  const Trajectory truth = straight(41);
  const auto e = trajectory_errors(truth, truth);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->ate_translation_m.count, 41u);
  EXPECT_DOUBLE_EQ(e->ate_translation_m.rmse, 0.0);
  EXPECT_EQ(e->rpe_translation_m.count, 10u);  // 10 m in 1 m pairs
  EXPECT_DOUBLE_EQ(e->rpe_translation_m.max, 0.0);
}

TEST(TrajectoryErrors, AShiftedEstimateHasAbsoluteButNoRelativeError) {
  const Trajectory truth = straight(41);
  Trajectory est = truth;
  for (auto& s : est) s.pose.y += 0.3;
  const auto e = trajectory_errors(est, truth);
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->ate_translation_m.rmse, 0.3, 1e-12);
  EXPECT_NEAR(e->ate_translation_m.median, 0.3, 1e-12);
  EXPECT_NEAR(e->rpe_translation_m.max, 0.0, 1e-12);
}

TEST(TrajectoryErrors, AHeadingDriftShowsPerMetreInTheRelativeError) {
  // The estimate turns 0.01 rad per metre while the truth drives straight: each 1 m pair is off by 0.01 rad.
  const Trajectory truth = straight(41);
  Trajectory est;
  Pose2D p{0, 0, 0};
  est.push_back({truth.front().time, p});
  for (std::size_t i = 1; i < truth.size(); ++i) {
    p.theta += 0.0025 / 2;
    p.x += 0.25 * std::cos(p.theta);
    p.y += 0.25 * std::sin(p.theta);
    p.theta += 0.0025 / 2;
    est.push_back({truth[i].time, p});
  }
  const auto e = trajectory_errors(est, truth);
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->rpe_heading_rad.mean, 0.01, 1e-9);
  EXPECT_NEAR(e->rpe_heading_rad.max, 0.01, 1e-9);
  // The absolute error grows with the distance driven, so its maximum is at the end.
  EXPECT_NEAR(e->ate_heading_rad.max, 0.1, 1e-9);
  EXPECT_GT(e->ate_translation_m.max, 0.4);
}

TEST(TrajectoryErrors, EstimatesOutsideTheTruthsTimeSpanAreLeftOut) {
  const Trajectory truth = straight(11);
  Trajectory est = truth;
  est.push_back({Time::s(100), {99, 99, 0}});
  const auto e = trajectory_errors(est, truth);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->ate_translation_m.count, 11u);
  EXPECT_DOUBLE_EQ(e->ate_translation_m.max, 0.0);
  EXPECT_FALSE(trajectory_errors({{Time::s(100), {0, 0, 0}}}, truth));
  EXPECT_THROW(trajectory_errors(truth, truth, 0.0), std::invalid_argument);
}

TEST(TrajectoryErrors, TruthIsInterpolatedAtTheEstimatesTimes) {
  const Trajectory truth = straight(11);
  const Trajectory est{{Time::ms(50), {0.125, 0.0, 0.0}}, {Time::ms(250), {0.625, 0.0, 0.0}}};
  const auto e = trajectory_errors(est, truth);
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->ate_translation_m.max, 0.0, 1e-12);
}

TEST(ErrorStatistics, MedianOfAnEvenCountIsTheMiddlePairsMean) {
  const auto s = error_statistics({4.0, 1.0, 3.0, 2.0});
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_NEAR(s.rmse, std::sqrt(7.5), 1e-12);
  EXPECT_EQ(error_statistics({}).count, 0u);
}

}  // namespace
}  // namespace smartobj::core::io

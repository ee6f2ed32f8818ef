#include "sim/batch/mean_interval.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "sim/batch/stats.hpp"

namespace smartobj::sim::batch {
namespace {

constexpr double kT1 = 12.706204736;  // 97.5 % Student t quantile, 1 degree of freedom

TEST(MeanInterval, NoIntervalFromOneValue) {
  const MeanInterval ci = mean_interval({0.7});
  EXPECT_EQ(ci.kind, IntervalKind::none);
  EXPECT_TRUE(std::isnan(ci.low));
  EXPECT_TRUE(std::isnan(ci.high));
  EXPECT_EQ(mean_interval({}).kind, IntervalKind::none);
  EXPECT_TRUE(std::isnan(describe({0.7}).ci_low));
}

// Two errors, 1 m and 3 m: mean 2, sd sqrt(2), so the t interval is 2 -+ 12.7, i.e. from -10.7 m.
TEST(MeanInterval, TwoNonNegativeValuesGiveTheTIntervalCutAtZero) {
  const MeanInterval ci = mean_interval({1.0, 3.0});
  EXPECT_EQ(ci.kind, IntervalKind::student_t_cut_at_zero);
  EXPECT_EQ(ci.low, 0.0);
  EXPECT_NEAR(ci.high, 2.0 + kT1, 1e-8);
  const MeanInterval counts = mean_interval({0.0, 2.0});
  EXPECT_EQ(counts.low, 0.0);
  EXPECT_NEAR(counts.high, 1.0 + kT1, 1e-8);
  const MeanInterval zeros = mean_interval({0.0, 0.0, 0.0});
  EXPECT_EQ(zeros.low, 0.0);
  EXPECT_EQ(zeros.high, 0.0);
}

TEST(MeanInterval, ANegativeValueOrARealSupportGivesTheWholeTInterval) {
  const MeanInterval ci = mean_interval({-1.0, 1.0, 3.0});
  EXPECT_EQ(ci.kind, IntervalKind::student_t);
  EXPECT_NEAR(ci.low, 1.0 - 4.302652730 * 2.0 / std::sqrt(3.0), 1e-8);
  const MeanInterval diff = mean_interval({1.0, 3.0}, Support::real);
  EXPECT_EQ(diff.kind, IntervalKind::student_t);
  EXPECT_NEAR(diff.low, 2.0 - kT1, 1e-8);
  EXPECT_EQ(describe({1.0, 3.0}, Support::real).ci_kind, IntervalKind::student_t);
}

// Exponential draws (mean 1) from a portable generator: -ln(1 - u), u from the top 53 bits.
std::vector<double> exponential_sample(std::mt19937_64& rng, std::size_t n) {
  std::vector<double> x(n);
  for (double& v : x) v = -std::log1p(-static_cast<double>(rng() >> 11) * 0x1p-53);
  return x;
}

// Away from zero (a large sample) nothing is cut: the interval is the t interval, around the true mean.
TEST(MeanInterval, LargeSampleIsTheUncutTIntervalAroundTheMean) {
  std::mt19937_64 rng(7);
  const std::vector<double> x = exponential_sample(rng, 2000);
  const MeanInterval cut = mean_interval(x);
  const MeanInterval t = mean_interval(x, Support::real);
  EXPECT_EQ(cut.low, t.low);
  EXPECT_EQ(cut.high, t.high);
  EXPECT_LT(cut.low, 1.0);
  EXPECT_GT(cut.high, 1.0);
  EXPECT_LT(cut.high - cut.low, 0.1);
}

// Skewed errors at n = 2: the t interval mostly reaches below zero, the cut one never does, and it covers the
// true mean exactly when the t interval does (the cut drops only impossible values).
TEST(MeanInterval, TheCutNeverGoesBelowZeroAndLosesNoCoverage) {
  std::mt19937_64 rng(11);
  int covered = 0, below_zero = 0;
  const int trials = 4000;
  for (int i = 0; i < trials; ++i) {
    const std::vector<double> x = exponential_sample(rng, 2);
    const MeanInterval cut = mean_interval(x);
    const MeanInterval t = mean_interval(x, Support::real);
    ASSERT_GE(cut.low, 0.0);
    const bool cut_covers = cut.low <= 1.0 && 1.0 <= cut.high;
    ASSERT_EQ(cut_covers, t.low <= 1.0 && 1.0 <= t.high);
    covered += cut_covers;
    below_zero += t.low < 0;
  }
  EXPECT_GT(below_zero, trials / 2);
  EXPECT_GT(covered, 0.88 * trials);  // about 92 %: the t interval's own shortfall for skewed data
}

}  // namespace
}  // namespace smartobj::sim::batch

#include "sim/batch/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace smartobj::sim::batch {
namespace {

TEST(Stats, MeanSdMedianOfAKnownSample) {
  const std::vector<double> x = {2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(mean(x), 5.0);
  EXPECT_NEAR(sample_sd(x), std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_DOUBLE_EQ(median(x), 4.5);
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2.0);
  EXPECT_TRUE(std::isnan(mean({})));
  EXPECT_TRUE(std::isnan(sample_sd({1.0})));
}

TEST(Stats, IncompleteBetaMatchesClosedForms) {
  EXPECT_NEAR(incomplete_beta(2, 3, 0.5), 11.0 / 16.0, 1e-13);  // binomial sum
  EXPECT_NEAR(incomplete_beta(1, 1, 0.3), 0.3, 1e-13);          // uniform
  EXPECT_NEAR(incomplete_beta(0.5, 0.5, 0.5), 0.5, 1e-13);      // arcsine, by symmetry
}

// Reference quantiles from standard t tables (R's qt to 9 digits).
TEST(Stats, StudentTQuantileMatchesTables) {
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706204736, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.302652730, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 5), 2.570581836, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 10), 2.228138852, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.042272456, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 199), 1.971956544, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.995, 4), 4.604094871, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.025, 10), -2.228138852, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.5, 7), 0.0, 1e-12);
  EXPECT_NEAR(student_t_quantile(0.975, 1e7), 1.959963985, 1e-6);  // tends to the normal quantile
  EXPECT_NEAR(student_t_cdf(2.228138852, 10), 0.975, 1e-9);
  EXPECT_THROW(student_t_quantile(1.0, 3), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(0.5, 0), std::invalid_argument);
}

TEST(Stats, ConfidenceIntervalOfTheMean) {
  const Stats s = describe({1, 2, 3, 4, 5});
  EXPECT_EQ(s.n, 5u);
  const double half = 2.776445105 * std::sqrt(2.5) / std::sqrt(5.0);
  EXPECT_NEAR(s.ci_low, 3 - half, 1e-8);
  EXPECT_NEAR(s.ci_high, 3 + half, 1e-8);
  const Stats one = describe({4.0});
  EXPECT_EQ(one.n, 1u);
  EXPECT_DOUBLE_EQ(one.mean, 4.0);
  EXPECT_TRUE(std::isnan(one.ci_low));
}

}  // namespace
}  // namespace smartobj::sim::batch

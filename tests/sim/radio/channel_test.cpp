#include "sim/radio/channel.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace smartobj::sim::radio {
namespace {

TEST(WallMap, LossIsSummedPerCrossing) {
  WallMap walls({{{1, -5}, {1, 5}, 4.0, "drywall"}, {{2, -5}, {2, 5}, 12.0, "concrete"}, {{10, -5}, {10, 5}, 3.0, ""}});
  int n = 0;
  EXPECT_DOUBLE_EQ(walls.loss_db({0, 0}, {3, 0}, &n), 16.0);
  EXPECT_EQ(n, 2);
  EXPECT_DOUBLE_EQ(walls.loss_db({0, 0}, {0.5, 0}, &n), 0.0);
  EXPECT_EQ(n, 0);
  EXPECT_DOUBLE_EQ(walls.loss_db({12, 1}, {0, 1}, &n), 19.0);  // direction does not matter
  EXPECT_EQ(n, 3);
  EXPECT_DOUBLE_EQ(walls.loss_db({0, 6}, {3, 6}, &n), 0.0);  // passes above the walls' ends
  EXPECT_THROW(WallMap({{{0, 0}, {0, 0}, 1.0, ""}}), std::invalid_argument);
}

TEST(Channel, MeanPowerIsEquationOneOffsetByTxPower) {
  WallMap none({});
  ChannelConfig c;
  Channel ch(c, none, 1);
  EXPECT_NEAR(ch.path_loss_power_dbm(0, 1.071467), -45.0, 1e-12);
  EXPECT_NEAR(ch.path_loss_power_dbm(0, 10.71467), -65.0, 1e-9);
  EXPECT_NEAR(ch.path_loss_power_dbm(-10, 10.71467), -75.0, 1e-9);
  EXPECT_NEAR(ch.path_loss_power_dbm(0, 0.0), ch.path_loss_power_dbm(0, c.min_distance_m), 1e-12);
}

TEST(Channel, ShadowingIsStaticForStaticLinksAndDecorrelatesWithMotion) {
  WallMap none({});
  ChannelConfig c;
  c.shadowing_sigma_db = 6.0;
  c.decorrelation_distance_m = 2.0;
  Channel ch(c, none, 7);
  const double s0 = ch.shadowing_db(1, {0, 0}, 2, {5, 0});
  EXPECT_EQ(ch.shadowing_db(2, {5, 0}, 1, {0, 0}), s0);  // symmetric, static
  // Across many links: variance sigma^2 and correlation exp(-1/2) after moving 1 m.
  double sum_a = 0, sum_b = 0, saa = 0, sbb = 0, sab = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const auto a = ch.shadowing_db(100, {0, 0}, static_cast<std::uint16_t>(200 + i), {5, 0});
    const auto b = ch.shadowing_db(100, {1, 0}, static_cast<std::uint16_t>(200 + i), {5, 0});
    sum_a += a, sum_b += b, saa += a * a, sbb += b * b, sab += a * b;
  }
  const double var_a = saa / n - (sum_a / n) * (sum_a / n);
  const double cov = sab / n - (sum_a / n) * (sum_b / n);
  const double corr = cov / std::sqrt(var_a * (sbb / n - (sum_b / n) * (sum_b / n)));
  EXPECT_NEAR(std::sqrt(var_a), 6.0, 0.3);
  EXPECT_NEAR(corr, std::exp(-0.5), 0.05);
}

TEST(Channel, RicianFadingHasUnitMeanGain) {
  WallMap none({});
  Channel ch(ChannelConfig{}, none, 1);
  core::common::Rng rng(3);
  double mean = 0;
  for (int i = 0; i < 20000; ++i) mean += std::pow(10.0, ch.fading_db(rng) / 10.0);
  EXPECT_NEAR(mean / 20000, 1.0, 0.02);
}

}  // namespace
}  // namespace smartobj::sim::radio

#include "core/slam/likelihood_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace smartobj::core::slam {
namespace {

TEST(LikelihoodGrid, CellsCoverTheBoundsWithinTheCap) {
  const LikelihoodGrid office({0, 0, 10, 8}, 2048);
  EXPECT_EQ(office.cells(), 50 * 40);  // 0.2 m cells, the floor
  EXPECT_NEAR(office.cell_m(), 0.2, 1e-12);
  const LikelihoodGrid hall({0, 0, 20, 20}, 2048);
  EXPECT_LE(hall.cells(), 2048 + 2 * 46);
  EXPECT_GT(hall.cell_m(), 0.4);
}

TEST(LikelihoodGrid, TheSplitSeesARivalPeakFarFromThePoint) {
  LikelihoodGrid grid({0, 0, 10, 8}, 2048);
  // Two bumps: the higher at (2, 2), a rival 1 lower at (8, 6); each packet adds the same function again.
  auto bumps = [](double x, double y) {
    const double a = -((x - 2) * (x - 2) + (y - 2) * (y - 2));
    const double b = -1.0 - ((x - 8) * (x - 8) + (y - 6) * (y - 6));
    return std::max(a, b);
  };
  for (int k = 0; k < 3; ++k) grid.add(bumps);
  const auto at_first = grid.best_split({2, 2}, 3.0);
  EXPECT_NEAR(at_first.inside, 0.0, 3 * 0.02);
  EXPECT_NEAR(at_first.outside, -3.0, 3 * 0.02);
  const auto at_second = grid.best_split({8, 6}, 3.0);
  EXPECT_NEAR(at_second.inside, -3.0, 3 * 0.02);
  EXPECT_NEAR(at_second.outside, 0.0, 3 * 0.02);
}

// Two Gaussian bumps of sigma 0.4 m, (2, 2) e^2 likelier than (8, 6): the mode is the first's mean and spread,
// with its share of the posterior; an excluded disc over it leaves the second.
TEST(LikelihoodGrid, ThePosteriorModeIsTheLikelierBumpAndItsSpread) {
  LikelihoodGrid grid({0, 0, 10, 8}, 2048);
  auto bumps = [](double x, double y) {
    const double a = -0.5 * ((x - 2) * (x - 2) + (y - 2) * (y - 2)) / 0.16;
    const double b = -2.0 - 0.5 * ((x - 8) * (x - 8) + (y - 6) * (y - 6)) / 0.16;
    return std::log(std::exp(a) + std::exp(b));
  };
  grid.add(bumps);
  const LikelihoodGrid::Mode m = grid.posterior_mode(3.0);
  EXPECT_NEAR(m.mean.x(), 2.0, 0.02);
  EXPECT_NEAR(m.mean.y(), 2.0, 0.02);
  // 0.16 m^2, plus the cell's own 0.2^2 / 12
  EXPECT_NEAR(m.cov(0, 0), 0.16 + 0.04 / 12.0, 0.01);
  EXPECT_NEAR(m.cov(1, 1), 0.16 + 0.04 / 12.0, 0.01);
  EXPECT_NEAR(m.cov(0, 1), 0.0, 0.005);
  EXPECT_NEAR(m.mass, 1.0 / (1.0 + std::exp(-2.0)), 0.01);

  grid.exclude({2, 2, 1.5});
  const LikelihoodGrid::Mode other = grid.posterior_mode(3.0);
  EXPECT_NEAR(other.mean.x(), 8.0, 0.02);
  EXPECT_NEAR(other.mean.y(), 6.0, 0.02);
  EXPECT_GT(other.mass, 0.99);
}

// A Gaussian bump of sigma 0.5 m at (3, 4): the draws have its mean and spread (to the cell's 0.2 m and the
// draw's noise), none lies in an excluded disc, and the same generator gives the same draws.
TEST(LikelihoodGrid, SamplesFollowThePosteriorOutsideTheDiscs) {
  LikelihoodGrid grid({0, 0, 10, 8}, 2048);
  grid.add([](double x, double y) { return -0.5 * ((x - 3) * (x - 3) + (y - 4) * (y - 4)) / 0.25; });
  common::Rng rng(7);
  const auto draws = grid.sample(4000, rng);
  ASSERT_EQ(draws.size(), 4000u);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : draws) mean += p;
  mean /= 4000.0;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : draws) cov += (p - mean) * (p - mean).transpose();
  cov /= 4000.0;
  EXPECT_NEAR(mean.x(), 3.0, 0.03);
  EXPECT_NEAR(mean.y(), 4.0, 0.03);
  // The bump's variance plus a cell's uniform spread, 0.2^2 / 12.
  EXPECT_NEAR(cov(0, 0), 0.25 + 0.04 / 12, 0.03);
  EXPECT_NEAR(cov(1, 1), 0.25 + 0.04 / 12, 0.03);
  EXPECT_NEAR(cov(0, 1), 0.0, 0.02);
  common::Rng again(7);
  EXPECT_EQ(grid.sample(4000, again), draws);

  grid.exclude({3.0, 4.0, 0.5});
  const auto outside = grid.sample(4000, rng);
  for (const auto& p : outside) ASSERT_GE((p - Eigen::Vector2d(3, 4)).norm(), 0.5) << p.transpose();
}

TEST(LikelihoodGrid, SamplesOfAnEmptyGridAreUniform) {
  const LikelihoodGrid grid({0, 0, 10, 8}, 2048);
  common::Rng rng(3);
  int west = 0;
  for (const auto& p : grid.sample(2000, rng)) {
    ASSERT_TRUE(p.x() >= 0 && p.x() < 10 && p.y() >= 0 && p.y() < 8) << p.transpose();
    west += p.x() < 5 ? 1 : 0;
  }
  EXPECT_EQ(west, 1000);  // systematic: each half of the cells gets its share to the draw
  EXPECT_TRUE(grid.sample(0, rng).empty());
}

}  // namespace
}  // namespace smartobj::core::slam

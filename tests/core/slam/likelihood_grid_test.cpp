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

}  // namespace
}  // namespace smartobj::core::slam

#include "core/slam/trilateration.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace smartobj::core::slam {
namespace {

TEST(Trilateration, ExactRangesGiveExactPosition) {
  TrilaterationInitialiser tri(TrilaterationConfig{});
  const Eigen::Vector2d mote(4.0, -1.5);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(3, 0),
                                  Eigen::Vector2d(3, 3)}) {
    EXPECT_FALSE(tri.ready());
    tri.add(p, (mote - p).norm(), 0.5);
  }
  ASSERT_TRUE(tri.ready());
  const auto fix = tri.solve();
  ASSERT_TRUE(fix.has_value());
  EXPECT_LT((fix->mean - mote).norm(), 1e-6);
  EXPECT_GT(fix->cov.determinant(), 0.0);
}

TEST(Trilateration, AlignedPositionsAreNotEnough) {
  TrilaterationInitialiser tri(TrilaterationConfig{});
  for (int i = 0; i < 20; ++i) tri.add({0.5 * i, 0.0}, 3.0, 0.5);
  EXPECT_FALSE(tri.ready());
  EXPECT_FALSE(tri.solve().has_value());
}

}  // namespace
}  // namespace smartobj::core::slam

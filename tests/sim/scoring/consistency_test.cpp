#include "sim/scoring/consistency.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace smartobj::sim::scoring {
namespace {

TEST(Consistency, ChiSquareQuantilesMatchTables) {
  EXPECT_NEAR(chi_square_quantile(3, 0.975), 9.348, 0.05);
  EXPECT_NEAR(chi_square_quantile(90, 0.995), 128.30, 0.3);
  EXPECT_NEAR(chi_square_quantile(90, 0.005), 59.20, 0.3);
  const NeesBand b = average_nees_band(3, 30, 0.99);
  EXPECT_NEAR(b.lower, 59.20 / 30, 0.01);
  EXPECT_NEAR(b.upper, 128.30 / 30, 0.01);
}

TEST(Consistency, NeesWrapsHeadingAndRejectsNonPd) {
  const Eigen::Matrix3d cov = Eigen::Vector3d(1.0, 4.0, 0.01).asDiagonal();
  const core::common::Pose2D truth{0, 0, std::numbers::pi - 0.05};
  const core::common::Pose2D est{1, 2, -std::numbers::pi + 0.05};  // 0.1 rad apart across the wrap
  EXPECT_NEAR(pose_nees(est, truth, cov), 1.0 + 1.0 + 1.0, 1e-9);
  EXPECT_TRUE(std::isinf(nees(Eigen::Vector2d(1, 1), Eigen::Matrix2d::Zero())));
}

TEST(Consistency, ErrorHelpers) {
  EXPECT_DOUBLE_EQ(position_error({3, 4}, {0, 0}), 5.0);
  EXPECT_DOUBLE_EQ(mean({1, 2, 3}), 2.0);
  EXPECT_DOUBLE_EQ(rms({3, 4}), std::sqrt(12.5));
  EXPECT_TRUE(std::isnan(mean({})));
}

}  // namespace
}  // namespace smartobj::sim::scoring

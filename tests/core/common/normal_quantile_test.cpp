#include "core/common/normal_quantile.hpp"

#include <gtest/gtest.h>

namespace smartobj::core::common {
namespace {

TEST(NormalQuantile, MatchesTabulatedValuesInTheCentreAndBothTails) {
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-12);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 2e-9);
  EXPECT_NEAR(normal_quantile(0.001), -3.090232306167814, 2e-9);
  EXPECT_NEAR(normal_quantile(0.99999), 4.264890793922825, 2e-9);
  for (double p : {1e-6, 0.01, 0.02425, 0.2, 0.7})
    EXPECT_NEAR(normal_quantile(p), -normal_quantile(1 - p), 1e-9) << p;
}

}  // namespace
}  // namespace smartobj::core::common

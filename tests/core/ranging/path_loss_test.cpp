#include "core/ranging/path_loss.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace smartobj::core::ranging {
namespace {

TEST(PathLoss, PaperConstantsAtReferenceDistance) {
  const PathLossModel m;
  // P = A at d0 by construction of eq. (1).
  EXPECT_NEAR(m.range_from_dbm(-45.0), 1.071467, 1e-12);
  // 20 dB below A with n_p = 2 is ten times d0.
  EXPECT_NEAR(m.range_from_dbm(-65.0), 10.71467, 1e-9);
  EXPECT_NEAR(m.expected_dbm(10.71467), -65.0, 1e-9);
}

TEST(PathLoss, RegisterConversionUsesOffset) {
  const PathLossModel m;
  EXPECT_DOUBLE_EQ(m.dbm_from_register(-20), -65.0);
  EXPECT_NEAR(m.range_from_register(-20), 10.71467, 1e-9);
}

TEST(PathLoss, InverseRoundTripsAndSlopeMatchesNumericalDerivative) {
  PathLossModel m;
  m.n_p = 2.7;
  m.a_dbm = -40.0;
  for (double d : {0.3, 1.0, 4.0, 17.0}) {
    EXPECT_NEAR(m.range_from_dbm(m.expected_dbm(d)), d, 1e-12 * d);
    const double h = 1e-6 * d;
    const double num = (m.expected_dbm(d + h) - m.expected_dbm(d - h)) / (2 * h);
    EXPECT_NEAR(m.dbm_slope_per_m(d), num, 1e-6 * std::abs(num));
  }
}

}  // namespace
}  // namespace smartobj::core::ranging

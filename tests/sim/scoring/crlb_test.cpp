#include "sim/scoring/crlb.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace smartobj::sim::scoring {
namespace {

TEST(Crlb, FourOrthogonalPositionsMatchClosedForm) {
  // Four positions at distance d on the axes: sum u u^T = 2 I, F = 2 b / d^2 I, RMS = d / sqrt(b).
  const double d = 3.0, sigma = 4.0, n = 2.0;
  const std::vector<core::common::Point2D> r = {{d, 0}, {-d, 0}, {0, d}, {0, -d}};
  const double b = std::pow(10 * n / (sigma * std::numbers::ln10), 2);
  EXPECT_NEAR(rss_crlb_rms(r, {0, 0}, sigma, n), d / std::sqrt(b), 1e-12);
}

TEST(Crlb, ScalesWithSigmaAndShrinksWithMoreMeasurements) {
  const std::vector<core::common::Point2D> r = {{1, 2}, {4, -1}, {-3, 0.5}};
  const double a = rss_crlb_rms(r, {0.5, 0.5}, 4.0, 2.0);
  EXPECT_NEAR(rss_crlb_rms(r, {0.5, 0.5}, 8.0, 2.0), 2 * a, 1e-12);
  std::vector<core::common::Point2D> r4;
  for (int i = 0; i < 4; ++i) r4.insert(r4.end(), r.begin(), r.end());
  EXPECT_NEAR(rss_crlb_rms(r4, {0.5, 0.5}, 4.0, 2.0), a / 2, 1e-12);
}

TEST(Crlb, CollinearDirectionsAreUnbounded) {
  const std::vector<core::common::Point2D> r = {{1, 0}, {2, 0}, {3, 0}};
  EXPECT_TRUE(std::isinf(rss_crlb_rms(r, {0, 0}, 4.0, 2.0)));
}

}  // namespace
}  // namespace smartobj::sim::scoring
